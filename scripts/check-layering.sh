#!/usr/bin/env bash
# The layering of docs/architecture.md, checked on the #include lines of the libraries: a folder
# may include its own headers and those of the folders it is allowed to use, nothing else of ours.
# Prints file:line, the include and what the folder may include for every include across a
# forbidden direction (or up the tree with ../) and exits 1; exits 0 when there is none. Takes
# well under a second; CI runs it first (.ci/run), and the test LayeringCheck runs it on this tree
# and on copies with a planted violation.
#
#   scripts/check-layering.sh [ROOT]    ROOT: the source tree to check (default: this one)
set -euo pipefail
root="${1:-$(dirname "$0")/..}"
cd "$root"

# A folder (the longest that contains a file decides) and the first components of the includes
# its files may use. Includes are spelled from each library's include root ("engine/vec3.hpp",
# "design/sobol_design.hpp", the study's own "campaign/...", "config/..."); a name without a
# folder is a header beside the file. tests/ and bench/ are not checked: a test target sees only
# the headers of what it links, which the compiler enforces.
rules="
engine            engine
optimizer/design  design
optimizer         optimizer design
csv               csv
reports           reports csv
study/config      config engine
study/store       store
study/simulation  simulation config store engine
study/validation  validation simulation config store engine
study/campaign    campaign simulation config store engine optimizer design csv reports
study/calibration calibration campaign simulation config store engine optimizer design csv reports
study/cli         cli calibration campaign validation simulation config store engine optimizer design csv reports
"
# Every first component that names one of our folders; any other (<vector>, <fmt/format.h>, a
# library's own "CLI/CLI.hpp") is not ours to check.
ours="engine optimizer design csv reports study config store simulation validation campaign calibration cli tests bench"

folders=()
for folder in engine optimizer csv reports study; do
  [[ -d "$folder" ]] && folders+=("$folder")
done
if [[ ${#folders[@]} -eq 0 ]]; then
  echo "check-layering: no engine/, optimizer/, csv/, reports/ or study/ under $(pwd)" >&2
  exit 2
fi

{
  grep -rnE --include='*.cpp' --include='*.hpp' --include='*.h' \
    '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]' "${folders[@]}" || [[ $? -eq 1 ]]
} |
  awk -v rules="$rules" -v ours="$ours" '
    BEGIN {
      n = split(rules, lines, "\n")
      for (i = 1; i <= n; ++i) {
        if (split(lines[i], words, " ") < 2) continue
        ++count
        folder[count] = words[1]
        allowed[count] = " "
        for (j = 2; j in words; ++j) allowed[count] = allowed[count] words[j] " "
      }
      split(ours, names, " ")
      for (i in names) our[names[i]] = 1
      bad = 0
    }
    {
      file = $0; sub(/:.*/, "", file)
      rest = substr($0, length(file) + 2)
      line = rest; sub(/:.*/, "", line)
      text = substr(rest, length(line) + 2)
      if (!match(text, /[<"][^">]*[">]/)) next
      path = substr(text, RSTART + 1, RLENGTH - 2)
      rule = 0
      for (i = 1; i <= count; ++i) {
        if (index(file, folder[i] "/") == 1 && (rule == 0 || length(folder[i]) > length(folder[rule]))) rule = i
      }
      if (rule == 0) next
      if (path ~ /(^|\/)\.\.(\/|$)/ || path ~ /^\//) {
        printf "%s:%s: #include %s: an include names a header by its place in the tree (../ or /); spell it from an include root\n", file, line, substr(text, RSTART, RLENGTH)
        bad = 1
        next
      }
      slash = index(path, "/")
      if (slash == 0) next  # a header beside the file, or a standard one
      first = substr(path, 1, slash - 1)
      if (!(first in our)) next
      if (index(allowed[rule], " " first " ") == 0) {
        printf "%s:%s: #include %s: %s/ may include only %s\n", file, line, substr(text, RSTART, RLENGTH), folder[rule], substr(allowed[rule], 2, length(allowed[rule]) - 2)
        bad = 1
      }
    }
    END { exit bad }
  ' || {
  echo "check-layering: includes across a forbidden direction (docs/architecture.md)" >&2
  exit 1
}
