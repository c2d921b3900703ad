#pragma once
// The analysis outputs in campaign.h5: /surrogate, /optimum, /sensitivity, /main_effects.
//
// The JSON and CSV files are the primary outputs; campaign.h5 carries the same content for h5py
// users, written by the store's single writer from those files so the two cannot disagree.

#include <filesystem>

#include "store/hdf5_writer.hpp"

namespace dmls::campaign {

/// Copies whichever analysis outputs exist in `directory` into the open file:
///   /surrogate       attribute json (surrogate.json); /surrogate/<response> attributes model,
///                    unit and datasets loo_rmse, loo_q2
///   /optimum         attribute json (optimum.json); /optimum/point/<factor> datasets
///   /sensitivity, /main_effects: one dataset per CSV column
void write_analysis_hdf5(store::Hdf5Writer& h5, const std::filesystem::path& directory);

}  // namespace dmls::campaign
