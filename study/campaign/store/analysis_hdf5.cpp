#include "campaign/store/analysis_hdf5.hpp"

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "reports/analysis_files.hpp"

namespace dmls::campaign {

namespace fs = std::filesystem;

namespace {

std::string text_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_csv(store::Hdf5Writer& h5, const std::string& group, const fs::path& file);

/// The surrogate's tables of `response` (written beside surrogate.json) as groups of `group`:
/// loo (leave-one-out predictions), grid (the map over two factors), slice_<factor key>.
void write_surrogate_tables(store::Hdf5Writer& h5, const std::string& group,
                            const fs::path& directory, const std::string& response,
                            const nlohmann::json& factors) {
  const auto table = [&](const std::string& name, const std::string& file) {
    const fs::path path = reports::analysis_file(directory, file);
    if (fs::exists(path)) write_csv(h5, group + "/" + name, path);
  };
  table("loo", "loo_" + response + ".csv");
  table("grid", "surrogate_grid_" + response + ".csv");
  for (const nlohmann::json& factor : factors) {
    const std::string key = factor.at("key");
    table("slice_" + key, "slice_" + response + "_" + key + ".csv");
  }
}

void write_surrogates(store::Hdf5Writer& h5, const std::string& text, const fs::path& directory) {
  const nlohmann::json record = nlohmann::json::parse(text);
  h5.group("/surrogate");
  h5.attribute("/surrogate", "json", text);
  for (const nlohmann::json& response : record.at("responses")) {
    const std::string group = "/surrogate/" + response.at("name").get<std::string>();
    const nlohmann::json& model = response.at("surrogate");
    h5.group(group);
    h5.attribute(group, "model", model.at("name").get<std::string>());
    h5.attribute(group, "unit", response.at("unit").get<std::string>());
    const nlohmann::json& loo = model.at("loo");
    for (const char* metric : {"rmse", "q2"}) {
      const double value = loo.at(metric).is_number() ? loo.at(metric).get<double>() : NAN;
      h5.write(group + "/loo_" + metric, std::vector<double>{value});
    }
    write_surrogate_tables(h5, group, directory, response.at("name"), record.at("factors"));
  }
}

void write_optimum(store::Hdf5Writer& h5, const std::string& text) {
  const nlohmann::json record = nlohmann::json::parse(text);
  h5.group("/optimum");
  h5.attribute("/optimum", "json", text);
  h5.group("/optimum/point");
  for (const auto& [factor, value] : record.at("point").items()) {
    h5.write("/optimum/point/" + factor, std::vector<double>{value.get<double>()},
             record.at("units").at(factor).get<std::string>());
  }
}

/// One dataset per column: numbers when every cell is one, else strings.
void write_csv(store::Hdf5Writer& h5, const std::string& group, const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string cell; std::getline(names, cell, ',');) header.push_back(cell);
  std::vector<std::vector<std::string>> columns(header.size());
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::size_t j = 0;
    for (std::string cell; j < header.size() && std::getline(cells, cell, ','); ++j) {
      columns[j].push_back(cell);
    }
  }
  h5.group(group);
  for (std::size_t j = 0; j < header.size(); ++j) {
    std::vector<double> numbers;
    for (const std::string& cell : columns[j]) {
      char* end = nullptr;
      const double value = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || *end != '\0') break;
      numbers.push_back(value);
    }
    if (numbers.size() == columns[j].size()) {
      h5.write(group + "/" + header[j], numbers);
    } else {
      h5.write(group + "/" + header[j], columns[j]);
    }
  }
}

}  // namespace

void write_analysis_hdf5(store::Hdf5Writer& h5, const fs::path& directory) {
  if (fs::exists(directory / "surrogate.json")) {
    write_surrogates(h5, text_of(directory / "surrogate.json"), directory);
  }
  if (fs::exists(directory / "optimum.json"))
    write_optimum(h5, text_of(directory / "optimum.json"));
  for (const char* table : {"sensitivity", "main_effects"}) {
    const fs::path path = reports::analysis_file(directory, std::string(table) + ".csv");
    if (fs::exists(path)) write_csv(h5, std::string("/") + table, path);
  }
}

}  // namespace dmls::campaign
