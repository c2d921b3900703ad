#!/usr/bin/env bash
# A screenshot of an output directory's report.html as a user sees it in a browser (headless
# Chromium), to look at after a change to the report:
#
#   scripts/report-screenshot.sh out/quickstart              # out/quickstart/report-screenshot.png
#   scripts/report-screenshot.sh out/quickstart shot.png 4000  # the first 4000 px
#
# Chromium comes from Debian (apt-get install chromium); nothing in the build or the tests needs it.
set -euo pipefail

directory=${1:?usage: scripts/report-screenshot.sh OUTPUT_DIR [PNG] [HEIGHT_PX]}
png=${2:-$directory/report-screenshot.png}
height=${3:-2400}
report="$directory/report.html"
[[ -f "$report" ]] || { echo "$report: no such file (run the campaign or dmls-study report first)" >&2; exit 2; }
[[ "$height" =~ ^[0-9]+$ ]] || { echo "height '$height' is not a number of pixels" >&2; exit 2; }
browser=$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)
[[ -n "$browser" ]] || { echo "no Chromium found: apt-get install chromium" >&2; exit 2; }

"$browser" --headless --disable-gpu --no-sandbox --hide-scrollbars \
  --window-size="1280,$height" --screenshot="$(realpath -m "$png")" \
  "file://$(realpath "$report")" 2>/dev/null
echo "$png"
