// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for bezmesh's restart path: the reading and checking of a frame
// (Apps/bezmesh/SavedState.h), given frames that are valid ones with edits.
//
// The input is not the frame itself but a script of edits to one of the valid frames of
// the seed folder (BEZMESH_FUZZ_FRAMES, frames written by bezmesh): byte 0 picks the
// frame, byte 1 how the edited grid is written (bezmesh's appended, compressed form; the
// same uncompressed, which is faster to write; or ASCII), then edits follow, each an
// operation byte and its operands:
// - a point's coordinate, a Bezier control point, or a node and its control point
//   together (so that a fold reaches the validity check);
// - a connectivity entry, a cell type, a cell's orientation;
// - a value of a Bezmesh array (integer or real, point, cell or field data), an array
//   removed or shortened;
// - bytes of the written XML text (ASCII frames only: no edit may make VTK's reader
//   allocate more than the text's numbers say).
// New values are nudges by ulps, relative and absolute shifts, copies of other values,
// special values (0, -0, infinities, NaN, huge, subnormal) or raw bits.
//
// For every input, readSavedState must return or throw Failure, without a crash, a leak,
// a hang or undefined behaviour (the build adds AddressSanitizer and UBSan), and when it
// returns, the state must be sound, checked independently of the path's own check: every
// triangle certified valid by its whole certificate (CurvedMesh::certify), the mesh
// consistent (CurvedMesh::check: topology, validity, boundary), time finite, step within
// 0..INT_MAX (bezmesh continues with an int step), and canonicalMesh of it (what bezmesh
// continues from) built. A broken property aborts, which libFuzzer reports with the
// input saved. With BEZMESH_FUZZ_DUMP=FILE, each input's frame is written to FILE (to turn
// a finding into a regression test).
#include "SavedState.h"

#include "Failure.h"

#include "vtkBezmeshArrays.h"

#include "Mesh/CanonicalMesh.h"
#include "Predicates/TriangleValidity.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
void require(bool condition, const char* what)
{
  if (!condition)
  {
    std::fprintf(stderr, "FuzzRestart: property broken: %s\n", what);
    std::abort();
  }
}

// The valid frames the edits start from, read once.
std::vector<vtkSmartPointer<vtkUnstructuredGrid>>& seedFrames()
{
  static std::vector<vtkSmartPointer<vtkUnstructuredGrid>> frames;
  return frames;
}

void readSeedFrames()
{
  const std::string folder = BEZMESH_FUZZ_FRAMES;
  std::vector<std::string> names;
  if (DIR* dir = opendir(folder.c_str()))
  {
    while (dirent* entry = readdir(dir))
    {
      const std::string name = entry->d_name;
      if (name.size() > 4 && name.compare(name.size() - 4, 4, ".vtu") == 0)
      {
        names.push_back(name);
      }
    }
    closedir(dir);
  }
  std::sort(names.begin(), names.end());
  for (const std::string& name : names)
  {
    const std::string path = folder + "/" + name;
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // A seed must itself pass the restart's checks: edits are made to valid frames.
    bezmesh_cli::readSavedState(bytes, path);
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->ReadFromInputStringOn();
    reader->SetInputString(bytes);
    reader->Update();
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->DeepCopy(reader->GetOutput());
    seedFrames().push_back(grid);
  }
  require(!seedFrames().empty(), "the seed folder holds frames (BEZMESH_FUZZ_FRAMES)");
}

// The fuzz bytes, read in order; zeros once they run out.
class Bytes
{
public:
  Bytes(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  bool done() const { return this->Next >= this->Size; }
  std::uint8_t byte() { return this->Next < this->Size ? this->Data[this->Next++] : 0; }
  std::uint32_t word()
  {
    std::uint32_t w = 0;
    for (int i = 0; i < 4; ++i)
    {
      w = (w << 8) | this->byte();
    }
    return w;
  }
  std::uint64_t quad() { return (std::uint64_t(this->word()) << 32) | this->word(); }
  // An index below `count` (count > 0).
  vtkIdType index(vtkIdType count) { return static_cast<vtkIdType>(this->word() % count); }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t Next = 0;
};

// A new value for `old`, of one of the kinds the file comment lists; `others` supplies
// a copy from elsewhere in the frame.
template <typename Other>
double newValue(Bytes& in, double old, Other others)
{
  const std::uint8_t kind = in.byte();
  switch (kind % 7)
  {
    case 0: // by ulps
    {
      const int ulps = static_cast<std::int8_t>(in.byte());
      double v = old;
      for (int i = 0; i < std::abs(ulps) && std::isfinite(v); ++i)
      {
        v = std::nextafter(v, ulps > 0 ? HUGE_VAL : -HUGE_VAL);
      }
      return v;
    }
    case 1: // relative
      return old * (1.0 + static_cast<std::int16_t>(in.word() & 0xffff) / 16384.0);
    case 2: // absolute, from 2^-40 to 2^23
    {
      const int exponent = static_cast<int>(in.byte() % 64) - 40;
      return old + std::ldexp(static_cast<std::int8_t>(in.byte()), exponent);
    }
    case 3:
      return others(in);
    case 4:
    {
      static const double special[] = { 0.0, -0.0, 1.0, -1.0, 0.5,
        std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::max(),
        -std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min(),
        std::numeric_limits<double>::min(), 1e300, -1e300, 1e-300, 2147483648.0, 9.3e18, -9.3e18,
        4294967296.0 };
      return special[in.byte() % (sizeof(special) / sizeof(special[0]))];
    }
    case 5: // a small integer (for the integer arrays)
      return static_cast<std::int8_t>(in.byte());
    default: // raw bits
    {
      const std::uint64_t bits = in.quad();
      double v;
      std::memcpy(&v, &bits, sizeof v);
      return v;
    }
  }
}

// The Bezmesh arrays an edit may change (those MeshFromGrid and GetTimeAndStep read).
vtkDataArray* pickArray(vtkUnstructuredGrid* grid, std::uint8_t which)
{
  switch (which % 7)
  {
    case 0:
      return grid->GetPointData()->GetArray(vtkBezmeshArrays::BezierControlPoint);
    case 1:
      return grid->GetPointData()->GetArray(vtkBezmeshArrays::BoundaryLoopId);
    case 2:
      return grid->GetPointData()->GetArray(vtkBezmeshArrays::BoundaryCurveId);
    case 3:
      return grid->GetPointData()->GetArray(vtkBezmeshArrays::BoundaryKnot);
    case 4:
      return grid->GetPointData()->GetArray(vtkBezmeshArrays::CornerFlag);
    case 5:
      return grid->GetCellData()->GetArray(vtkBezmeshArrays::ObjectId);
    default:
      return (which / 7) % 2 ? grid->GetFieldData()->GetArray(vtkBezmeshArrays::Step)
                             : grid->GetFieldData()->GetArray(vtkBezmeshArrays::Time);
  }
}

struct XmlEdit
{
  std::uint32_t offset;
  std::uint8_t value;
};

// Applies the edits of `in` to `grid`; the XML byte edits are returned for later.
std::vector<XmlEdit> applyEdits(Bytes& in, vtkUnstructuredGrid* grid)
{
  std::vector<XmlEdit> xmlEdits;
  vtkNew<vtkIdList> ids;
  while (!in.done())
  {
    const vtkIdType points = grid->GetNumberOfPoints();
    const vtkIdType cells = grid->GetNumberOfCells();
    vtkDataArray* controls = grid->GetPointData()->GetArray(vtkBezmeshArrays::BezierControlPoint);
    auto anyCoordinate = [&](Bytes& from)
    {
      double p[3];
      grid->GetPoint(from.index(points), p);
      return p[from.byte() % 2];
    };
    const std::uint8_t operation = in.byte();
    switch (operation % 11)
    {
      case 0: // a node's coordinate
      case 1: // a control point's coordinate
      {
        vtkDataArray* target =
          operation % 11 == 0 || !controls ? grid->GetPoints()->GetData() : controls;
        if (target->GetNumberOfTuples() == 0)
        {
          break; // the control points' array was shortened to nothing
        }
        const vtkIdType p = in.index(target->GetNumberOfTuples());
        const int k = in.byte() % target->GetNumberOfComponents();
        target->SetComponent(p, k, newValue(in, target->GetComponent(p, k), anyCoordinate));
        break;
      }
      case 2: // a node of a cell and its control point, consistently
      {
        const vtkIdType c = in.index(cells);
        const int node = in.byte() % 6;
        const int k = in.byte() % 2;
        grid->GetCellPoints(c, ids);
        bool inRange = ids->GetNumberOfIds() == 6 && controls;
        for (vtkIdType i = 0; inRange && i < 6; ++i)
        {
          inRange = ids->GetId(i) >= 0 && ids->GetId(i) < points &&
            ids->GetId(i) < controls->GetNumberOfTuples();
        }
        if (!inRange)
        {
          break; // after edits of the connectivity or the control points' array
        }
        const vtkIdType p = ids->GetId(node);
        const double control = newValue(in, controls->GetComponent(p, k), anyCoordinate);
        controls->SetComponent(p, k, control);
        double position = control;
        if (node >= 3)
        {
          const double a = grid->GetPoint(ids->GetId(node - 3))[k];
          const double b = grid->GetPoint(ids->GetId((node - 2) % 3))[k];
          position = 0.25 * (a + b) + 0.5 * control;
        }
        grid->GetPoints()->GetData()->SetComponent(p, k, position);
        break;
      }
      case 3: // a connectivity entry (ids -1 and `points` included: out of range)
      {
        const vtkIdType c = in.index(cells);
        grid->GetCellPoints(c, ids);
        if (ids->GetNumberOfIds() == 0)
        {
          break;
        }
        const vtkIdType slot = in.index(ids->GetNumberOfIds());
        ids->SetId(slot, in.index(points + 2) - 1);
        grid->ReplaceCell(c, static_cast<int>(ids->GetNumberOfIds()), ids->GetPointer(0));
        break;
      }
      case 4: // a cell type
      {
        static const unsigned char types[] = { VTK_TRIANGLE, VTK_QUAD, VTK_VERTEX,
          VTK_QUADRATIC_EDGE, VTK_QUADRATIC_QUAD, VTK_EMPTY_CELL, VTK_POLYGON };
        const vtkIdType c = in.index(cells);
        grid->GetCellTypesArray()->SetValue(c, types[in.byte() % (sizeof(types))]);
        break;
      }
      case 5: // a cell's orientation or its nodes rotated
      {
        const vtkIdType c = in.index(cells);
        grid->GetCellPoints(c, ids);
        if (ids->GetNumberOfIds() != 6)
        {
          break;
        }
        const vtkIdType n[6] = { ids->GetId(0), ids->GetId(1), ids->GetId(2), ids->GetId(3),
          ids->GetId(4), ids->GetId(5) };
        const vtkIdType reversed[6] = { n[0], n[2], n[1], n[5], n[4], n[3] };
        const vtkIdType rotated[6] = { n[1], n[2], n[0], n[4], n[5], n[3] };
        grid->ReplaceCell(c, 6, in.byte() % 2 ? reversed : rotated);
        break;
      }
      case 6: // a value of an array
      case 7:
      {
        vtkDataArray* array = pickArray(grid, in.byte());
        if (!array || array->GetNumberOfValues() == 0)
        {
          break;
        }
        const vtkIdType tuple = in.index(array->GetNumberOfTuples());
        const int k = in.byte() % array->GetNumberOfComponents();
        auto anyValue = [array](Bytes& from)
        {
          return array->GetComponent(
            from.index(array->GetNumberOfTuples()), from.byte() % array->GetNumberOfComponents());
        };
        const double v = newValue(in, array->GetComponent(tuple, k), anyValue);
        if (array->GetDataType() == VTK_DOUBLE || array->GetDataType() == VTK_FLOAT ||
          (std::isfinite(v) && std::abs(v) < 1e9))
        {
          array->SetComponent(tuple, k, v); // integer arrays take finite values in range
        }
        break;
      }
      case 8: // an array removed
      {
        const std::uint8_t which = in.byte();
        if (vtkDataArray* array = pickArray(grid, which))
        {
          const std::string name = array->GetName();
          grid->GetPointData()->RemoveArray(name.c_str());
          grid->GetCellData()->RemoveArray(name.c_str());
          grid->GetFieldData()->RemoveArray(name.c_str());
        }
        break;
      }
      case 9: // an array shortened
      {
        if (vtkDataArray* array = pickArray(grid, in.byte()))
        {
          if (array->GetNumberOfTuples() > 0)
          {
            array->SetNumberOfTuples(in.index(array->GetNumberOfTuples()));
          }
        }
        break;
      }
      default: // bytes of the written text
      {
        const std::uint32_t offset = in.word();
        xmlEdits.push_back({ offset, in.byte() });
        break;
      }
    }
  }
  return xmlEdits;
}

enum class Encoding
{
  Bezmesh,      // appended, compressed: what bezmesh writes
  Uncompressed, // appended
  Ascii         // the only one the text edits apply to
};

// The edited frame's bytes: the grid written in `encoding`, with the text edits if ASCII.
std::string frameBytes(
  vtkUnstructuredGrid* grid, Encoding encoding, const std::vector<XmlEdit>& edits)
{
  const bool ascii = encoding == Encoding::Ascii;
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->WriteToOutputStringOn();
  if (ascii)
  {
    writer->SetDataModeToAscii();
  }
  if (encoding == Encoding::Uncompressed)
  {
    writer->SetCompressorTypeToNone();
  }
  if (writer->Write() != 1)
  {
    return std::string();
  }
  std::string bytes = writer->GetOutputString();
  if (ascii && !bytes.empty())
  {
    for (const XmlEdit& edit : edits)
    {
      bytes[edit.offset % bytes.size()] = static_cast<char>(edit.value);
    }
  }
  return bytes;
}

void requireSound(const bezmesh_cli::SavedState& state)
{
  require(std::isfinite(state.time), "an accepted frame's time is finite");
  require(state.step >= 0 && state.step <= INT_MAX, "an accepted frame's step is an int >= 0");
  require(state.mesh.triangleCount() > 0, "an accepted frame has triangles");
  for (bezmesh::TriangleId t : state.mesh.triangleIds())
  {
    require(state.mesh.certify(t).validity == bezmesh::Validity::Valid,
      "every triangle of an accepted frame is certified valid");
  }
  bezmesh::MeshCheckOptions options;
  options.checkDelaunay = false; // maintenance leaves edges it may not flip; not a defect
  const bezmesh::MeshCheckReport report = state.mesh.check(options);
  if (!report.valid)
  {
    for (const std::string& message : report.messages)
    {
      std::fprintf(stderr, "FuzzRestart: %s\n", message.c_str());
    }
  }
  require(report.valid, "an accepted frame's mesh passes CurvedMesh::check");
  require(bezmesh::canonicalMesh(state.mesh).triangleCount() == state.mesh.triangleCount(),
    "canonicalMesh keeps every triangle");
}
} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  readSeedFrames();
  // VTK's reader reports each broken frame on stderr; the run's own report is enough.
  vtkObject::GlobalWarningDisplayOff();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Bytes in(data, size);
  const std::vector<vtkSmartPointer<vtkUnstructuredGrid>>& seeds = seedFrames();
  vtkNew<vtkUnstructuredGrid> grid;
  grid->DeepCopy(seeds[in.byte() % seeds.size()]);
  // Mostly uncompressed: zlib's setup for each compressed frame costs more than the rest.
  const std::uint8_t written = in.byte() % 8;
  const Encoding encoding = written == 0 ? Encoding::Bezmesh
    : written < 5                        ? Encoding::Uncompressed
                                         : Encoding::Ascii;
  const std::vector<XmlEdit> xmlEdits = applyEdits(in, grid);
  const std::string bytes = frameBytes(grid, encoding, xmlEdits);
  if (const char* dump = std::getenv("BEZMESH_FUZZ_DUMP"))
  {
    std::ofstream(dump, std::ios::binary) << bytes; // the frame of an input, for a regression test
  }
  try
  {
    requireSound(bezmesh_cli::readSavedState(bytes, "fuzzed.vtu"));
  }
  catch (const bezmesh_cli::Failure& failure)
  {
    const std::string message = failure.what();
    require(message.rfind("--restart: 'fuzzed.vtu' ", 0) == 0, "a refusal names the frame");
    require(message.find('\n') == std::string::npos, "a refusal is one line");
  }
  return 0;
}
