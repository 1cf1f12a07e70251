// SPDX-License-Identifier: MIT
/// @file
/// @brief binout.h5: the time-history series of glstat, matsum, rbdout, nodout, rcforc, sphout and
///        elout in one HDF5 file.
///
/// Layout: one group per history type (`/glstat`, `/matsum`, ...), each with an extendible 1-D
/// `time` and `cycle` dataset and one dataset per quantity; per-entity quantities are 2-D
/// [time, entity] with the entity IDs in `ids`. Every quantity dataset has a string attribute
/// `units` naming its dimension in the deck's consistent units ("energy", "length/time", ...).
/// The file is flushed after every sample, and `time` is extended last, so a killed run leaves a
/// file that opens and whose `time` length counts only complete samples.
#pragma once
#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "io/history_files.hpp"
#include "model/model.hpp"
#include "state/history.hpp"

namespace pontoon::io {

class BinoutH5Writer {
 public:
  /// Creates (truncates) `path` and one group per requested history file.
  BinoutH5Writer(const model::Model& m, const std::filesystem::path& path, const std::string& title);
  ~BinoutH5Writer();
  BinoutH5Writer(const BinoutH5Writer&) = delete;
  BinoutH5Writer& operator=(const BinoutH5Writer&) = delete;

  /// Appends one row to every group that is due at this sample, then flushes the file.
  void write(const state::HistorySample& s);
  void close();
  bool has_group(HistoryFile f) const { return groups_[static_cast<std::size_t>(f)] != nullptr; }

  class Group;  ///< implementation detail (one HDF5 group and its datasets)

 private:
  long long file_ = -1;  ///< hid_t (kept opaque so that hdf5.h stays out of this header)
  EntityLookup lookup_;
  std::array<std::unique_ptr<Group>, kHistoryFiles.size()> groups_;
};

}  // namespace pontoon::io
