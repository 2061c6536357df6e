// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/vtk_unstructured_grid_io.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <charconv>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "core/io/atomic_file_writer.hpp"
#include "core/io/unstructured_cell_types.hpp"
#include "core/io/keep_hex_cell_entries.hpp"

namespace hxs {
namespace {

// Receives VTK's error and warning events. With an observer attached, VTK reports through it
// instead of its output window, so nothing is printed.
class MessageCollector : public vtkCommand {
 public:
  static MessageCollector* New() { return new MessageCollector; }
  void Execute(vtkObject*, unsigned long event, void* call_data) override {
    std::string text = call_data ? static_cast<const char*>(call_data) : "unknown problem";
    // VTK prefixes "ERROR: In <source file>, line <n>\n<class> (<address>): "; keep the rest.
    const size_t paren = text.find("): ");
    if (paren != std::string::npos) text = text.substr(paren + 3);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    (event == vtkCommand::ErrorEvent ? errors : warnings).push_back(text);
  }
  std::vector<std::string> errors;
  std::vector<std::string> warnings;
};

void observe(vtkObject* object, MessageCollector* collector) {
  object->AddObserver(vtkCommand::ErrorEvent, collector);
  object->AddObserver(vtkCommand::WarningEvent, collector);
}

// VTK allocates what the XML header declares before reading any data, so absurd counts are
// refused first. Compressed data may legitimately be much smaller than what it expands to;
// 4096 times the file size (plus 64 MB) leaves real files far inside the bound.
void check_declared_sizes(const std::string& file, std::string_view bytes) {
  const size_t xml_end = std::min(bytes.size(), bytes.find("<AppendedData"));
  const std::string_view xml = bytes.substr(0, xml_end);
  const double budget = 4096.0 * static_cast<double>(bytes.size()) + 64.0 * 1024 * 1024;
  for (const char* attribute : {"NumberOfPoints=\"", "NumberOfCells=\""}) {
    const std::string_view key = attribute;
    for (size_t at = xml.find(key); at != std::string_view::npos; at = xml.find(key, at + 1)) {
      const char* first = xml.data() + at + key.size();
      const char* last = xml.data() + xml.size();
      int64_t n = 0;
      const auto r = std::from_chars(first, last, n);
      if (r.ec == std::errc::result_out_of_range || (r.ec == std::errc() && (n < 0 || 24.0 * n > budget)))
        throw Error(ErrorCode::Format, file + ": the VTU header declares " + std::string(first, r.ptr) + " " +
                                           (key[8] == 'P' ? "points" : "cells") + ", more than a file of " +
                                           std::to_string(bytes.size()) + " bytes can hold");
    }
  }
}

DataArray to_data_array(vtkDataArray* a, const std::string& fallback_name, bool on_cells) {
  DataArray out;
  out.name = (a->GetName() && *a->GetName()) ? a->GetName() : fallback_name;
  out.on_cells = on_cells;
  out.components = a->GetNumberOfComponents();
  switch (a->GetDataType()) {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
      out.type = DataType::Int32;
      break;
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      out.type = DataType::Int64;
      break;
    default:
      out.type = DataType::Float64;
  }
  const vtkIdType tuples = a->GetNumberOfTuples();
  out.values.resize(static_cast<size_t>(tuples) * static_cast<size_t>(out.components));
  for (vtkIdType t = 0; t < tuples; ++t)
    for (int c = 0; c < out.components; ++c)
      out.values[static_cast<size_t>(t) * static_cast<size_t>(out.components) + static_cast<size_t>(c)] =
          a->GetComponent(t, c);
  return out;
}

}  // namespace

ReadResult read_vtu(const std::string& file, std::string_view bytes, const ReadOptions& options) {
  if (bytes.empty()) throw Error(ErrorCode::Format, file + ": empty file");
  check_declared_sizes(file, bytes);
  vtkNew<MessageCollector> messages;
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  observe(reader, messages);
  observe(reader->GetExecutive(), messages);  // the pipeline reports the reader's failure again
  reader->SetReaderErrorObserver(messages);
  reader->SetParserErrorObserver(messages);
  reader->ReadFromInputStringOn();
  reader->SetInputString(std::string(bytes));
  reader->Update();
  if (!messages->errors.empty() || reader->GetErrorCode() != 0) {
    const std::string why = messages->errors.empty() ? "the file could not be read" : messages->errors.front();
    throw Error(ErrorCode::Format, file + ": VTK: " + why);
  }
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (!grid) throw Error(ErrorCode::Format, file + ": VTK returned no unstructured grid");

  ReadResult out;
  out.format = MeshFormat::Vtu;
  for (const std::string& w : messages->warnings) out.notes.push_back("VTK warning: " + w);
  const vtkIdType nv = grid->GetNumberOfPoints();
  std::vector<double> xyz(static_cast<size_t>(3 * nv));
  for (vtkIdType i = 0; i < nv; ++i) {
    double p[3];
    grid->GetPoint(i, p);
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p[k]))
        throw Error(ErrorCode::Format,
                    file + ": point " + std::to_string(i) + " has a non-finite coordinate " + std::string(1, "xyz"[k]));
      xyz[static_cast<size_t>(3 * i + k)] = p[k];
    }
  }
  const vtkIdType num_cells = grid->GetNumberOfCells();
  std::vector<int64_t> hexes;
  hexes.reserve(static_cast<size_t>(8 * num_cells));
  std::vector<char> is_hex(static_cast<size_t>(num_cells), 0);
  std::map<int64_t, int64_t> skipped;
  int64_t voxels = 0, type10 = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < num_cells; ++c) {
    const int type = grid->GetCellType(c);
    grid->GetCellPoints(c, ids);
    const vtkIdType k = ids->GetNumberOfIds();
    const std::string cell = file + ": cell " + std::to_string(c);
    if (!vtk_cell::name(type)) throw Error(ErrorCode::Format, cell + " has unknown cell type " + std::to_string(type));
    const bool hex_as_tetra = type == vtk_cell::kTetra && k == 8;
    if (hex_as_tetra && !options.accept_hex_as_cell_type_10)
      throw Error(ErrorCode::Format,
                  cell + " has 8 ids under cell type 10 (VTK_TETRA, 4 ids); some writers store hexahedra this way. "
                         "To read such cells as hexahedra set ReadOptions::accept_hex_as_cell_type_10 "
                         "(hxs_read_options.accept_hex_as_cell_type_10, CLI flag --accept-cell-type-10)");
    const int expected = vtk_cell::nodes(type);
    if (!hex_as_tetra && expected >= 0 && k != expected)
      throw Error(ErrorCode::Format, cell + " of " + vtk_cell::describe(type) + " has " + std::to_string(k) +
                                         " ids; that type has " + std::to_string(expected));
    for (vtkIdType j = 0; j < k; ++j) {
      const vtkIdType v = ids->GetId(j);
      if (v < 0 || v >= nv)
        throw Error(ErrorCode::Format,
                    cell + " uses vertex " + std::to_string(v) + " of " + std::to_string(static_cast<int64_t>(nv)));
    }
    if (type == vtk_cell::kHexahedron || hex_as_tetra) {
      for (int j = 0; j < 8; ++j) hexes.push_back(ids->GetId(j));
      is_hex[static_cast<size_t>(c)] = 1;
      if (hex_as_tetra) ++type10;
    } else if (type == vtk_cell::kVoxel) {
      for (int j = 0; j < 8; ++j) hexes.push_back(ids->GetId(vtk_cell::kVoxelToHex[j]));
      is_hex[static_cast<size_t>(c)] = 1;
      ++voxels;
    } else {
      ++skipped[type];
    }
  }
  const int64_t num_hexes = static_cast<int64_t>(hexes.size() / 8);

  for (const bool on_cells : {false, true}) {
    vtkFieldData* data = on_cells ? static_cast<vtkFieldData*>(grid->GetCellData())
                                  : static_cast<vtkFieldData*>(grid->GetPointData());
    for (int i = 0; i < data->GetNumberOfArrays(); ++i) {
      vtkDataArray* a = data->GetArray(i);
      if (!a) {
        const char* name = data->GetAbstractArray(i) ? data->GetAbstractArray(i)->GetName() : nullptr;
        out.notes.push_back(std::string("skipped non-numeric ") + (on_cells ? "cell" : "point") + " array '" +
                            (name ? name : "") + "'");
        continue;
      }
      DataArray d = to_data_array(a, std::string(on_cells ? "cell_array_" : "point_array_") + std::to_string(i), on_cells);
      if (num_hexes != num_cells) keep_hex_cell_entries(is_hex, d);
      out.arrays.push_back(std::move(d));
    }
  }
  if (grid->GetFieldData() && grid->GetFieldData()->GetNumberOfArrays() > 0)
    out.notes.push_back("ignored " + std::to_string(grid->GetFieldData()->GetNumberOfArrays()) +
                        " dataset field array(s)");
  for (const auto& [type, count] : skipped)
    out.notes.push_back("skipped " + std::to_string(count) + " cells of " + vtk_cell::describe(type));
  if (voxels > 0)
    out.notes.push_back("read " + std::to_string(voxels) + " cells of type 11 (voxel) as hexahedra, corners reordered");
  if (type10 > 0)
    out.notes.push_back("read " + std::to_string(type10) +
                        " cells of type 10 (tetra) with 8 ids as hexahedra (accept_hex_as_cell_type_10)");
  if (num_hexes == 0) out.notes.push_back("the file has no hexahedra: the mesh is empty");
  out.mesh = HexMesh(std::move(xyz), std::move(hexes));
  return out;
}

void write_vtu(const std::string& path, const HexMesh& mesh, const std::vector<DataArray>& arrays) {
  AtomicFileWriter out(path);  // first, so a missing folder fails before any work
  const int64_t nv = mesh.num_vertices();
  const int64_t nh = mesh.num_hexes();
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(nv);
  std::copy(mesh.coordinates().begin(), mesh.coordinates().end(), xyz->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  grid->SetPoints(points);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(nh + 1);
  for (int64_t h = 0; h <= nh; ++h) offsets->SetValue(h, 8 * h);
  connectivity->SetNumberOfValues(8 * nh);
  std::copy(mesh.hexes().begin(), mesh.hexes().end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(VTK_HEXAHEDRON, cells);
  for (const DataArray& a : arrays) {
    vtkSmartPointer<vtkDataArray> values;
    if (a.type == DataType::Int32)
      values = vtkSmartPointer<vtkIntArray>::New();
    else if (a.type == DataType::Int64)
      values = vtkSmartPointer<vtkTypeInt64Array>::New();
    else
      values = vtkSmartPointer<vtkDoubleArray>::New();
    values->SetName(a.name.c_str());
    values->SetNumberOfComponents(a.components);
    values->SetNumberOfTuples(static_cast<vtkIdType>(a.values.size() / static_cast<size_t>(a.components)));
    for (size_t i = 0; i < a.values.size(); ++i)
      values->SetComponent(static_cast<vtkIdType>(i / static_cast<size_t>(a.components)),
                           static_cast<int>(i % static_cast<size_t>(a.components)), a.values[i]);
    if (a.on_cells)
      grid->GetCellData()->AddArray(values);
    else
      grid->GetPointData()->AddArray(values);
  }
  vtkNew<MessageCollector> messages;
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  observe(writer, messages);
  observe(writer->GetExecutive(), messages);
  writer->SetInputData(grid);
  writer->WriteToOutputStringOn();
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetHeaderTypeToUInt64();
  writer->SetIdTypeToInt64();
  if (writer->Write() != 1 || !messages->errors.empty()) {
    const std::string why = messages->errors.empty() ? "writing failed" : messages->errors.front();
    throw Error(ErrorCode::Io, path + ": VTK: " + why);
  }
  out.write(writer->GetOutputString());
  out.commit();
}

}  // namespace hxs
