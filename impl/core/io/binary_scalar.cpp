// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/binary_scalar.hpp"

#include <cstring>

#include "core/io/text_scanner.hpp"

namespace hxs {
namespace {

struct NamedType {
  const char* name;
  ScalarKind kind;
  int bytes;
};

constexpr ScalarKind I = ScalarKind::Int, U = ScalarKind::UInt, F = ScalarKind::Float;

constexpr NamedType kLegacyVtk[] = {
    {"char", I, 1},          {"signed_char", I, 1},    {"unsigned_char", U, 1},      {"short", I, 2},
    {"unsigned_short", U, 2}, {"int", I, 4},            {"unsigned_int", U, 4},       {"long", I, 8},
    {"unsigned_long", U, 8},  {"long_long", I, 8},      {"unsigned_long_long", U, 8}, {"vtkidtype", I, 8},
    {"vtktypeint8", I, 1},    {"vtktypeuint8", U, 1},   {"vtktypeint16", I, 2},       {"vtktypeuint16", U, 2},
    {"vtktypeint32", I, 4},   {"vtktypeuint32", U, 4},  {"vtktypeint64", I, 8},       {"vtktypeuint64", U, 8},
    {"float", F, 4},          {"double", F, 8},         {"vtktypefloat32", F, 4},     {"vtktypefloat64", F, 8},
};
constexpr NamedType kVtkXml[] = {
    {"Int8", I, 1},  {"UInt8", U, 1},  {"Int16", I, 2}, {"UInt16", U, 2},  {"Int32", I, 4},
    {"UInt32", U, 4}, {"Int64", I, 8}, {"UInt64", U, 8}, {"Float32", F, 4}, {"Float64", F, 8},
};
constexpr NamedType kPly[] = {
    {"char", I, 1},  {"int8", I, 1},  {"uchar", U, 1},  {"uint8", U, 1},    {"short", I, 2},  {"int16", I, 2},
    {"ushort", U, 2}, {"uint16", U, 2}, {"int", I, 4},   {"int32", I, 4},    {"uint", U, 4},   {"uint32", U, 4},
    {"float", F, 4}, {"float32", F, 4}, {"double", F, 8}, {"float64", F, 8},
};

template <size_t N>
bool find(const NamedType (&table)[N], std::string_view name, bool ignore_case, ScalarType& out) {
  for (const NamedType& e : table)
    if (ignore_case ? iequals(name, e.name) : name == e.name) {
      out = ScalarType{e.kind, e.bytes};
      return true;
    }
  return false;
}

}  // namespace

bool scalar_type_from_name(ScalarNames names, std::string_view name, ScalarType& out) {
  switch (names) {
    case ScalarNames::LegacyVtk:
      return find(kLegacyVtk, name, true, out);
    case ScalarNames::VtkXml:
      return find(kVtkXml, name, false, out);
    case ScalarNames::Ply:
      return find(kPly, name, false, out);
  }
  return false;
}

uint64_t load_scalar_bits(const char* p, int bytes, bool big_endian) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) {
    const int k = big_endian ? i : bytes - 1 - i;
    v = (v << 8) | static_cast<unsigned char>(p[k]);
  }
  return v;
}

double decode_scalar(const ScalarType& t, const char* p, bool big_endian) {
  const uint64_t u = load_scalar_bits(p, t.bytes, big_endian);
  switch (t.kind) {
    case ScalarKind::Float:
      if (t.bytes == 4) {
        const uint32_t b = static_cast<uint32_t>(u);
        float f;
        std::memcpy(&f, &b, 4);
        return f;
      } else {
        double d;
        std::memcpy(&d, &u, 8);
        return d;
      }
    case ScalarKind::Int: {
      const int shift = 64 - 8 * t.bytes;
      return static_cast<double>(static_cast<int64_t>(u << shift) >> shift);
    }
    case ScalarKind::UInt:
      return static_cast<double>(u);
  }
  return 0;
}

bool scalar_fits(const ScalarType& t, int64_t v) {
  if (t.kind == ScalarKind::Float || t.bytes >= 8) return t.kind != ScalarKind::UInt || v >= 0;
  const int64_t span = int64_t(1) << (8 * t.bytes);
  return t.kind == ScalarKind::UInt ? (v >= 0 && v < span) : (v >= -span / 2 && v < span / 2);
}

DataType data_type_of(const ScalarType& t) {
  if (t.kind == ScalarKind::Float) return DataType::Float64;
  if ((t.kind == ScalarKind::Int && t.bytes <= 4) || (t.kind == ScalarKind::UInt && t.bytes <= 2)) return DataType::Int32;
  return DataType::Int64;
}

}  // namespace hxs
