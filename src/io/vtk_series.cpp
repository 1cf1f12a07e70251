// SPDX-License-Identifier: MIT
/// @file
/// @brief VtkSeriesWriter: Frame -> vtkUnstructuredGrid / vtkPolyData / vtkMultiBlockDataSet,
///        written with VTK's XML writers under a temporary folder and renamed into place.
#include "io/vtk_series.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>
#include <system_error>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLMultiBlockDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkXMLWriter.h>

#include "core/diagnostics.hpp"

namespace fs = std::filesystem;

namespace pontoon::io {
namespace {

/// Arrays whose values are IDs or flags: written as Int32 so that thresholds and selections by
/// part work the usual way in ParaView.
bool is_integer_array(const std::string& name) {
  return name == "part_id" || name == "eroded" || name == "active" || name == "neighbours" ||
         name == "element_id" || name == "node_id" || name == "particle_id";
}

vtkSmartPointer<vtkDataArray> make_array(const state::FrameArray& a, std::size_t tuples,
                                         const std::string& block, const char* where) {
  const int nc = std::max(1, a.components);
  if (a.values.size() != tuples * static_cast<std::size_t>(nc)) {
    throw Error("d3plot output: " + std::string(where) + " array '" + a.name + "' of block '" +
                block + "' has " + std::to_string(a.values.size()) + " values, expected " +
                std::to_string(tuples) + " x " + std::to_string(nc));
  }
  vtkSmartPointer<vtkDataArray> arr;
  if (is_integer_array(a.name)) {
    auto ia = vtkSmartPointer<vtkIntArray>::New();
    ia->SetNumberOfComponents(nc);
    ia->SetNumberOfTuples(static_cast<vtkIdType>(tuples));
    int* p = ia->GetPointer(0);
    for (std::size_t i = 0; i < a.values.size(); ++i) p[i] = static_cast<int>(a.values[i]);
    arr = ia;
  } else {
    auto da = vtkSmartPointer<vtkDoubleArray>::New();
    da->SetNumberOfComponents(nc);
    da->SetNumberOfTuples(static_cast<vtkIdType>(tuples));
    std::copy(a.values.begin(), a.values.end(), da->GetPointer(0));
    arr = da;
  }
  arr->SetName(a.name.c_str());
  if (nc == 6) {  // symmetric tensors in LS-DYNA's Voigt order
    static const char* names[6] = {"xx", "yy", "zz", "xy", "yz", "zx"};
    for (int c = 0; c < 6; ++c) arr->SetComponentName(c, names[c]);
  }
  return arr;
}

vtkSmartPointer<vtkPoints> make_points(const state::FrameBlock& b) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(b.points.size()));
  auto* dst = static_cast<double*>(pts->GetVoidPointer(0));
  for (std::size_t i = 0; i < b.points.size(); ++i) {
    dst[3 * i] = b.points[i].x();
    dst[3 * i + 1] = b.points[i].y();
    dst[3 * i + 2] = b.points[i].z();
  }
  return pts;
}

void add_time(vtkDataObject* obj, const state::Frame& f) {
  vtkNew<vtkDoubleArray> t;
  t->SetName("TimeValue");
  t->SetNumberOfTuples(1);
  t->SetValue(0, f.time);
  vtkNew<vtkTypeInt64Array> c;
  c->SetName("cycle");
  c->SetNumberOfTuples(1);
  c->SetValue(0, f.cycle);
  obj->GetFieldData()->AddArray(t);
  obj->GetFieldData()->AddArray(c);
}

void add_arrays(vtkDataSet* ds, const state::FrameBlock& b, std::size_t n_cells) {
  for (const auto& a : b.point_data) {
    ds->GetPointData()->AddArray(make_array(a, b.points.size(), b.name, "point"));
  }
  for (const auto& a : b.cell_data) {
    ds->GetCellData()->AddArray(make_array(a, n_cells, b.name, "cell"));
  }
}

vtkSmartPointer<vtkDataSet> make_dataset(const state::FrameBlock& b, const state::Frame& f) {
  const std::size_t np = b.points.size();
  if (b.kind == state::FrameBlock::Kind::Points) {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(make_points(b));
    vtkNew<vtkIdTypeArray> offsets, conn;
    offsets->SetNumberOfTuples(static_cast<vtkIdType>(np + 1));
    conn->SetNumberOfTuples(static_cast<vtkIdType>(np));
    vtkIdType* po = offsets->GetPointer(0);
    vtkIdType* pc = conn->GetPointer(0);
    for (std::size_t i = 0; i <= np; ++i) po[i] = static_cast<vtkIdType>(i);
    for (std::size_t i = 0; i < np; ++i) pc[i] = static_cast<vtkIdType>(i);
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, conn);
    pd->SetVerts(verts);
    add_arrays(pd, b, np);
    add_time(pd, f);
    return pd;
  }
  const std::size_t nc = b.cell_types.size();
  if (b.offsets.size() != nc) {
    throw Error("d3plot output: block '" + b.name + "' has " + std::to_string(nc) +
                " cell types but " + std::to_string(b.offsets.size()) + " offsets");
  }
  const std::int64_t nconn = nc ? b.offsets.back() : 0;
  if (nconn != static_cast<std::int64_t>(b.connectivity.size())) {
    throw Error("d3plot output: block '" + b.name + "': connectivity size does not match offsets");
  }
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->SetPoints(make_points(b));
  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfTuples(static_cast<vtkIdType>(nc + 1));
  offsets->SetValue(0, 0);
  std::int64_t prev = 0;
  for (std::size_t i = 0; i < nc; ++i) {
    if (b.offsets[i] < prev) throw Error("d3plot output: block '" + b.name + "': offsets decrease");
    prev = b.offsets[i];
    offsets->SetValue(static_cast<vtkIdType>(i + 1), static_cast<vtkIdType>(b.offsets[i]));
  }
  conn->SetNumberOfTuples(static_cast<vtkIdType>(b.connectivity.size()));
  for (std::size_t i = 0; i < b.connectivity.size(); ++i) {
    const auto p = b.connectivity[i];
    if (p < 0 || p >= static_cast<std::int64_t>(np)) {
      throw Error("d3plot output: block '" + b.name + "': point index " + std::to_string(p) +
                  " out of range");
    }
    conn->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(p));
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, conn);
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfTuples(static_cast<vtkIdType>(nc));
  for (std::size_t i = 0; i < nc; ++i) types->SetValue(static_cast<vtkIdType>(i), b.cell_types[i]);
  ug->SetCells(types, cells);
  add_arrays(ug, b, nc);
  add_time(ug, f);
  return ug;
}

void configure(vtkXMLWriter* w) {
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToZLib();
  w->SetCompressionLevel(1);  // fastest deflate: a frame costs about a third of level 5's time
  w->SetHeaderTypeToUInt64();
}

void write_with(vtkXMLWriter* w, vtkDataObject* obj, const fs::path& file) {
  configure(w);
  w->SetInputData(obj);
  w->SetFileName(file.string().c_str());
  errno = 0;
  if (w->Write() != 1 || w->GetErrorCode() != vtkErrorCode::NoError) {
    const unsigned long code = w->GetErrorCode();
    const int err = errno;
    std::string why = err ? std::strerror(err)
                    : code == vtkErrorCode::OutOfDiskSpaceError ? "out of disk space"
                    : code == vtkErrorCode::CannotOpenFileError ? "cannot open the file"
                                                                : "write failed";
    throw Error("d3plot output: cannot write " + file.string() + ": " + why);
  }
}

/// Renames `from` onto `to`, replacing a directory left there by an earlier run.
void replace(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (fs::is_directory(to, ec)) fs::remove_all(to, ec);
  fs::rename(from, to, ec);
  if (ec) throw Error("d3plot output: cannot rename " + from.string() + " to " + to.string() + ": " + ec.message());
}

std::string xml_escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

/// A .vtm of named empty blocks (no data files), with the state's time in its field data.
void write_empty_multiblock(const state::Frame& f, const fs::path& file) {
  std::ofstream out(file, std::ios::trunc);
  char t[64];
  std::snprintf(t, sizeof t, "%.17g", f.time);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <vtkMultiBlockDataSet>\n";
  for (std::size_t i = 0; i < f.blocks.size(); ++i)
    out << "    <DataSet index=\"" << i << "\" name=\"" << xml_escape(f.blocks[i].name) << "\"/>\n";
  out << "  </vtkMultiBlockDataSet>\n"
      << "  <FieldData>\n"
      << "    <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">" << t
      << "</DataArray>\n"
      << "    <DataArray type=\"Int64\" Name=\"cycle\" NumberOfTuples=\"1\" format=\"ascii\">" << f.cycle
      << "</DataArray>\n"
      << "  </FieldData>\n"
      << "</VTKFile>\n";
  out.flush();
  if (!out) throw Error("d3plot output: cannot write " + file.string() + ": " + std::strerror(errno));
}

}  // namespace

VtkSeriesWriter::VtkSeriesWriter(fs::path out_dir, std::string base, bool resume)
    : dir_(std::move(out_dir)), base_(std::move(base)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw Error("d3plot output: cannot create directory " + dir_.string() + ": " + ec.message());
  if (resume) return;
  // Leftovers of an earlier run under our names would be mistaken for this run's states.
  const std::regex state_re("^" + base_ + "_[0-9]+(\\.vt[mup])?$");
  const std::regex tmp_re("^\\." + base_ + "(_[0-9]+)?\\..*tmp$");
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string name = e.path().filename().string();
    if (name == base_ + ".pvd" || std::regex_match(name, state_re) || std::regex_match(name, tmp_re)) {
      stale.push_back(e.path());
    }
  }
  for (const auto& p : stale) fs::remove_all(p, ec);
}

void VtkSeriesWriter::restart(state::RestartArchive& a) {
  a.section("vtk series");
  std::uint64_t n = entries_.size();
  a.all(n, multiblock_);
  if (a.loading()) entries_.resize(n);
  for (auto& e : entries_) a.all(e.time, e.file);
  if (!a.loading()) return;
  // states numbered from entries_.size() on were written after the dump
  const std::regex state_re("^" + base_ + "_([0-9]+)(\\.vt[mup])?$");
  std::error_code ec;
  std::vector<fs::path> later;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string name = e.path().filename().string();
    std::smatch m;
    if (std::regex_match(name, m, state_re) && std::stoull(m[1].str()) >= entries_.size()) later.push_back(e.path());
  }
  for (const auto& p : later) fs::remove_all(p, ec);
  for (const auto& e : entries_)
    if (!fs::exists(dir_ / e.file, ec))
      throw Error("d3plot output: " + (dir_ / e.file).string() + ", listed in the restart dump, is missing");
  write_index();
}

const VtkSeriesWriter::Entry& VtkSeriesWriter::write(const state::Frame& frame) {
  try {
    return write_state(frame);
  } catch (...) {
    // A failed state (disk full, ...) leaves no temporary behind; the states listed stay intact.
    std::error_code ec;
    char stem_buf[64];
    std::snprintf(stem_buf, sizeof stem_buf, "_%04zu", entries_.size());
    fs::remove_all(dir_ / ("." + base_ + stem_buf + ".tmp"), ec);
    fs::remove(dir_ / ("." + base_ + ".pvd.tmp"), ec);
    throw;
  }
}

const VtkSeriesWriter::Entry& VtkSeriesWriter::write_state(const state::Frame& frame) {
  char stem_buf[64];
  std::snprintf(stem_buf, sizeof stem_buf, "_%04zu", entries_.size());
  const std::string stem = base_ + stem_buf;
  const fs::path tmp = dir_ / ("." + stem + ".tmp");
  std::error_code ec;
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  if (ec) throw Error("d3plot output: cannot create " + tmp.string() + ": " + ec.message());

  if (frame.blocks.size() > 1) multiblock_ = true;
  std::string file;
  if (!multiblock_ && frame.blocks.size() <= 1) {
    // No block at all (a deck with nodes and no elements): an empty unstructured grid.
    const state::FrameBlock none;
    const auto& b = frame.blocks.empty() ? none : frame.blocks.front();
    auto ds = make_dataset(b, frame);
    if (b.kind == state::FrameBlock::Kind::Points) {
      file = stem + ".vtp";
      vtkNew<vtkXMLPolyDataWriter> w;
      write_with(w, ds, tmp / file);
    } else {
      file = stem + ".vtu";
      vtkNew<vtkXMLUnstructuredGridWriter> w;
      write_with(w, ds, tmp / file);
    }
  } else {
    multiblock_ = true;
    file = stem + ".vtm";
    vtkNew<vtkMultiBlockDataSet> mb;
    mb->SetNumberOfBlocks(static_cast<unsigned>(frame.blocks.size()));
    for (std::size_t i = 0; i < frame.blocks.size(); ++i) {
      auto ds = make_dataset(frame.blocks[i], frame);
      mb->SetBlock(static_cast<unsigned>(i), ds);
      mb->GetMetaData(static_cast<unsigned>(i))->Set(vtkCompositeDataSet::NAME(), frame.blocks[i].name.c_str());
    }
    add_time(mb, frame);
    // VTK writes no .vtm when no block has data: the index of empty blocks is written here
    // instead, in the form VTK's reader takes.
    const bool any_data = std::any_of(frame.blocks.begin(), frame.blocks.end(),
                                      [](const state::FrameBlock& b) { return !b.points.empty(); });
    if (any_data) {
      vtkNew<vtkXMLMultiBlockDataWriter> w;
      write_with(w, mb, tmp / file);
    }
    if (!fs::exists(tmp / file)) write_empty_multiblock(frame, tmp / file);
    // The pieces live in <stem>/ next to the .vtm, referenced by relative paths.
    if (fs::exists(tmp / stem)) replace(tmp / stem, dir_ / stem);
  }
  // The data file is the commit point of the state; the index follows.
  replace(tmp / file, dir_ / file);
  fs::remove_all(tmp, ec);
  entries_.push_back({frame.time, file});
  write_index();
  return entries_.back();
}

void VtkSeriesWriter::write_index() const {
  const fs::path tmp = dir_ / ("." + base_ + ".pvd.tmp");
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    char t[64];
    for (const auto& e : entries_) {
      std::snprintf(t, sizeof t, "%.17g", e.time);
      out << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << xml_escape(e.file)
          << "\"/>\n";
    }
    out << "  </Collection>\n</VTKFile>\n";
    out.flush();
    if (!out) throw Error("d3plot output: cannot write " + tmp.string() + ": " + std::strerror(errno));
  }
  replace(tmp, index_path());
}

}  // namespace pontoon::io
