#include "point_slice.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <set>

namespace dmls::campaign {

namespace {

int parse_id(const std::string& whole, const std::string& part) {
  int id = 0;
  const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), id);
  if (error != std::errc() || end != part.data() + part.size() || part.empty()) {
    throw BadPointSlice(fmt::format(
        "--points {}: '{}' is not a point id; give ids or ranges such as 1-12,20", whole, part));
  }
  if (id < 1) {
    throw BadPointSlice(fmt::format(
        "--points {}: point ids start at 1 (the ids of results.csv and points/000001)", whole));
  }
  return id;
}

}  // namespace

PointSlice parse_point_slice(const std::string& text) {
  PointSlice slice{text, {}};
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string part = text.substr(begin, comma - begin);
    const std::size_t dash = part.find('-');
    const int first = parse_id(text, part.substr(0, dash));
    const int last = dash == std::string::npos ? first : parse_id(text, part.substr(dash + 1));
    if (last < first) {
      throw BadPointSlice(
          fmt::format("--points {}: the range {} ends before it starts", text, part));
    }
    slice.ranges.emplace_back(first, last);
    begin = comma + 1;
  }
  return slice;
}

std::string PointSlice::directory_name() const {
  std::string name = text;
  std::replace(name.begin(), name.end(), ',', '_');
  return name;
}

std::vector<int> PointSlice::ids_within(long design_points) const {
  std::set<int> ids;
  for (const auto& [first, last] : ranges) {
    if (last > design_points) {
      throw BadPointSlice(
          fmt::format("--points {}: the design has {} points, so there is no point {}", text,
                      design_points, last));
    }
    for (int id = first; id <= last; ++id) ids.insert(id);
  }
  return {ids.begin(), ids.end()};
}

}  // namespace dmls::campaign
