#pragma once
// The tiny campaign of the campaign tests (a 0.36 x 0.3 mm bed of 60 um powder, so that a run
// takes seconds) and the reading of its CSV tables.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace dmls::testing {

/// The campaign file: `samples` LHS points over laser power and speed, plus `extra_factor`.
inline std::string tiny_campaign(int samples, const std::string& extra_factor = "",
                                 const std::string& hold = "0.5 ms") {
  return R"([campaign]
name = "tiny"
seed = 3

[material]
preset = "15-5PH"

[powder]
diameter = "60 um"

[bed]
length = "0.36 mm"
width = "0.3 mm"
layer_thickness = "0.12 mm"

[laser]
spot_diameter = "120 um"
margin = "0.06 mm"
hatch = "0.06 mm"

[[stage]]
type = "deposit"

[[stage]]
type = "recoat"

[[stage]]
type = "laser"

[[stage]]
type = "hold"
duration = ")" +
         hold + R"("

[design]
method = "lhs"
samples = )" +
         std::to_string(samples) + R"(

[[design.factor]]
key = "laser.power"
min = "100 W"
max = "300 W"

[[design.factor]]
key = "laser.speed"
min = "800 mm/s"
max = "1000 mm/s"
)" + extra_factor;
}

/// The tiny campaign's simulation input, without its [campaign] and [design] sections: one run.
inline std::string tiny_simulation() {
  const std::string campaign = tiny_campaign(2);
  const std::size_t start = campaign.find("[material]");
  return campaign.substr(start, campaign.find("[design]") - start);
}

/// The tiny campaign on powder of 60 +- 0.5 um, which a layer thinner than about 60 um loses to
/// the recoat's blade: the input is not refused (without a lower truncation the normal
/// distribution may hold smaller particles), so only the bed's simulation finds it.
inline std::string on_powder_a_thin_layer_loses(std::string text) {
  const std::string mono = "diameter = \"60 um\"";
  text.replace(text.find(mono), mono.size(),
               "distribution = \"normal\"\ndiameter = \"60 um\"\ndiameter_sd = \"0.5 um\"");
  return text;
}

/// The tiny campaign whose one bed cannot be made: a 50 um layer of that powder, which the
/// recoat sweeps off entirely.
inline std::string without_a_bed(const std::string& campaign) {
  std::string text = on_powder_a_thin_layer_loses(campaign);
  const std::string layer = "layer_thickness = \"0.12 mm\"";
  text.replace(text.find(layer), layer.size(), "layer_thickness = \"50 um\"");
  return text;
}

/// The rows of a CSV file as cells.
inline std::vector<std::vector<std::string>> csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

inline std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
}

}  // namespace dmls::testing
