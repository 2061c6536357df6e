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
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "core/error.hpp"
#include "core/io/atomic_file_writer.hpp"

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

}  // namespace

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
