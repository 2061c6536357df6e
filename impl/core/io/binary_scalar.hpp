// SPDX-License-Identifier: BSD-3-Clause
// Numeric value types of binary file bodies (legacy VTK, VTU, PLY): their kind and width,
// decoding in either byte order, range checks for ASCII integers, and the DataType an array
// of that type is kept as.
#pragma once
#include <cstdint>
#include <string_view>

#include "core/io/mesh_io_types.hpp"

namespace hxs {

enum class ScalarKind { Int, UInt, Float };

struct ScalarType {
  ScalarKind kind = ScalarKind::Float;
  int bytes = 8;  ///< 1, 2, 4 or 8
};

/// Whose type names: legacy VTK (vtkDataReader's list, case-insensitive: "unsigned_char",
/// "vtktypeint64", ...), VTK XML ("UInt8", "Float64", ...), PLY ("uchar", "int32", ...).
enum class ScalarNames { LegacyVtk, VtkXml, Ply };

/// The type called `name` in that vocabulary; false if there is none (bit and string types
/// are none: callers say what they do with those).
bool scalar_type_from_name(ScalarNames names, std::string_view name, ScalarType& out);

/// The `bytes` (1 to 8) bytes at `p` as an unsigned integer, in the given byte order.
uint64_t load_scalar_bits(const char* p, int bytes, bool big_endian);
/// The value of type `t` at `p` as a double (integers sign-extended, exact up to 2^53).
double decode_scalar(const ScalarType& t, const char* p, bool big_endian);
/// True if the integer `v` is a value of type `t` (an 8-bit unsigned 300 or -5 is not).
bool scalar_fits(const ScalarType& t, int64_t v);
/// Integer types whose every value fits in 32 bits are kept as Int32, others as Int64,
/// floating types as Float64.
DataType data_type_of(const ScalarType& t);

}  // namespace hxs
