#include "scan_path.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>

namespace dmls::engine {

namespace {

// Relative slack in "as many lines as fit": an area exactly six hatches wide must give six lines
// although 0.6e-3 / 1e-4 is not exactly 6 in floating point.
constexpr double kFitTolerance = 1e-9;

struct Point {
  double x, y;
};

double dot(Point p, Point q) {
  return p.x * q.x + p.y * q.y;
}
double distance(Point p, Point q) {
  return std::hypot(q.x - p.x, q.y - p.y);
}

// A hatch line clipped to the area, from its lower to its higher parameter along the lines.
struct Chord {
  Point a, b;
};

// The unit vectors along the lines and across them (along, turned by +90 degrees).
struct Frame {
  Point along, across;
};

Frame frame_of(double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return {{c, s}, {-s, c}};
}

[[noreturn]] void reject(std::string_view message) {
  throw std::invalid_argument(fmt::format("scan path: {}", message));
}

void require_finite(double value, std::string_view what) {
  if (!std::isfinite(value)) reject(fmt::format("{} must be finite (got {})", what, value));
}

void require_positive(double value, std::string_view what) {
  require_finite(value, what);
  if (!(value > 0.0)) reject(fmt::format("{} must be positive (got {})", what, value));
}

void require_increasing(double lo, double hi, std::string_view axis) {
  require_finite(lo, fmt::format("area {}_min", axis));
  require_finite(hi, fmt::format("area {}_max", axis));
  if (!(hi > lo)) {
    reject(fmt::format("area {0}_max ({1}) must be above {0}_min ({2})", axis, hi, lo));
  }
}

void check(const ScanSettings& s) {
  require_increasing(s.area.x_min, s.area.x_max, "x");
  require_increasing(s.area.y_min, s.area.y_max, "y");
  require_positive(s.hatch, "hatch");
  require_positive(s.speed, "speed");
  require_positive(s.jump_speed, "jump_speed");
  require_finite(s.hatch_angle, "hatch_angle");
}

Point corner_point(const ScanRectangle& a, StartCorner corner) {
  const bool high_x = corner == StartCorner::xmax_ymin || corner == StartCorner::xmax_ymax;
  const bool high_y = corner == StartCorner::xmin_ymax || corner == StartCorner::xmax_ymax;
  return {high_x ? a.x_max : a.x_min, high_y ? a.y_max : a.y_min};
}

// Narrows [t_lo, t_hi] to the parameters t where origin + t * step lies in [lo, hi]: one slab of
// the rectangle.
void clip_to_slab(double origin, double step, double lo, double hi, double& t_lo, double& t_hi) {
  if (step == 0.0) {
    if (origin < lo || origin > hi) t_hi = -std::numeric_limits<double>::infinity();
    return;
  }
  const double t_a = (lo - origin) / step;
  const double t_b = (hi - origin) / step;
  t_lo = std::max(t_lo, std::min(t_a, t_b));
  t_hi = std::min(t_hi, std::max(t_a, t_b));
}

// The line at `offset` across the lines clipped to the area, or nothing when the chord is empty.
std::optional<Chord> chord_at(const ScanRectangle& a, const Frame& f, double offset) {
  const Point origin{offset * f.across.x, offset * f.across.y};
  double t_lo = -std::numeric_limits<double>::infinity();
  double t_hi = std::numeric_limits<double>::infinity();
  clip_to_slab(origin.x, f.along.x, a.x_min, a.x_max, t_lo, t_hi);
  clip_to_slab(origin.y, f.along.y, a.y_min, a.y_max, t_lo, t_hi);
  if (!(t_hi > t_lo)) return std::nullopt;
  // Clamped because the rotation's round-off may put an end a hair outside the area.
  const auto point = [&](double t) {
    return Point{std::clamp(origin.x + t * f.along.x, a.x_min, a.x_max),
                 std::clamp(origin.y + t * f.along.y, a.y_min, a.y_max)};
  };
  const Chord chord{point(t_lo), point(t_hi)};
  if (!(distance(chord.a, chord.b) > 0.0)) return std::nullopt;
  return chord;
}

// The hatch lines in scan order, by the placement rule documented on ScanPath.
std::vector<Chord> hatch_chords(const ScanSettings& s) {
  const Frame f = frame_of(s.hatch_angle);
  const ScanRectangle& a = s.area;
  const std::array<Point, 4> corners{
      {{a.x_min, a.y_min}, {a.x_max, a.y_min}, {a.x_min, a.y_max}, {a.x_max, a.y_max}}};
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Point& c : corners) {
    lo = std::min(lo, dot(c, f.across));
    hi = std::max(hi, dot(c, f.across));
  }
  const double start = dot(corner_point(a, s.corner), f.across);
  const bool from_low = start - lo <= hi - start;
  const auto count = static_cast<std::int64_t>(std::floor((hi - lo) / s.hatch + kFitTolerance));
  std::vector<Chord> chords;
  for (std::int64_t k = 0; k < count; ++k) {
    const double step = (static_cast<double>(k) + 0.5) * s.hatch;
    if (const auto chord = chord_at(a, f, from_low ? lo + step : hi - step)) {
      chords.push_back(*chord);
    }
  }
  if (chords.empty()) {
    reject(fmt::format("the area is {} m across the scan lines, narrower than one hatch ({} m)",
                       hi - lo, s.hatch));
  }
  return chords;
}

// Whether a chord run from `from`'s side starts at its end b.
bool starts_at_b(const Chord& chord, Point from) {
  return distance(chord.b, from) < distance(chord.a, from);
}

}  // namespace

ScanPath::ScanPath(const ScanSettings& settings) : settings_(settings) {
  check(settings_);
  const std::vector<Chord> chords = hatch_chords(settings_);
  const bool first_reversed =
      starts_at_b(chords.front(), corner_point(settings_.area, settings_.corner));
  const bool serpentine = settings_.pattern == ScanPattern::serpentine;
  const double turn_speed = serpentine ? settings_.speed : settings_.jump_speed;
  for (std::size_t i = 0; i < chords.size(); ++i) {
    const Chord& c = chords[i];
    const Point previous_end = i == 0 ? Point{} : Point{segments_.back().x1, segments_.back().y1};
    const bool reversed = i > 0 && serpentine ? starts_at_b(c, previous_end) : first_reversed;
    const Point start = reversed ? c.b : c.a;
    const Point end = reversed ? c.a : c.b;
    if (i > 0) append(previous_end.x, previous_end.y, start.x, start.y, turn_speed, false);
    append(start.x, start.y, end.x, end.y, settings_.speed, true);
  }
}

void ScanPath::append(double x0, double y0, double x1, double y1, double speed, bool beam_on) {
  const double start = segments_.empty() ? 0.0 : segments_.back().end_time;
  const double length = std::hypot(x1 - x0, y1 - y0);
  segments_.push_back({x0, y0, x1, y1, start, start + length / speed, beam_on});
  if (beam_on) scanned_length_ += length;
}

BeamPose ScanPath::at(double t) const {
  const double time = std::clamp(t, 0.0, duration());
  // The last segment starting at or before `time`; the first starts at 0, so there is one.
  const auto after =
      std::upper_bound(segments_.begin(), segments_.end(), time,
                       [](double value, const ScanSegment& s) { return value < s.start_time; });
  const ScanSegment& s = *std::prev(after);
  const double dx = s.x1 - s.x0;
  const double dy = s.y1 - s.y0;
  const double length = std::hypot(dx, dy);
  const double f = std::min((time - s.start_time) / (s.end_time - s.start_time), 1.0);
  return {s.x0 + f * dx, s.y0 + f * dy, dx / length, dy / length, s.beam_on};
}

void ScanPath::write_csv(const std::string& path) const {
  const auto fail = [&] {
    throw std::runtime_error(fmt::format("cannot write the scan path to {}", path));
  };
  std::ofstream out(path);
  if (!out) fail();
  out << "segment,x0,y0,x1,y1,start_time,end_time,beam_on\n";
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const ScanSegment& s = segments_[i];
    out << fmt::format("{},{},{},{},{},{},{},{}\n", i, s.x0, s.y0, s.x1, s.y1, s.start_time,
                       s.end_time, s.beam_on ? 1 : 0);
  }
  out.flush();
  if (!out) fail();
}

}  // namespace dmls::engine
