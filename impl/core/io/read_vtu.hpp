// SPDX-License-Identifier: BSD-3-Clause
// Strict, bounded reader of VTK XML unstructured grids (.vtu) of our own: the XML through
// expat (vtu_document.hpp), the data decoded here. No byte reaches VTK's reader, whose
// parser trusts offsets and header words (corrupted files made it crash, divide by zero or
// ask for 2^63 bytes). A reader of our own rather than a validator in front of VTK: a
// validator would have to mirror every path of VTK's parser (and follow it as VTK changes)
// before anyone could say that what it lets through cannot crash VTK; here the code that
// checks a size is the code that uses it.
//
// Read: VTKFile type UnstructuredGrid, any version; byte_order LittleEndian/BigEndian;
// header_type UInt32/UInt64; DataArray formats ascii, binary (inline base64) and appended
// (raw or base64); no compressor or vtkZLibDataCompressor (zlib; LZ4 and LZMA give
// Error(Unsupported)); types Int8..UInt64, Float32, Float64; one or more Pieces, appended
// in order. Every header word, offset, block size and value count is checked against the
// bytes that are actually there before anything is allocated for it, each zlib block may
// claim at most zlib's maximum expansion of its compressed size, and decompression grows
// memory only with the output actually produced. Cells are checked as by the legacy reader
// (read_legacy_vtk.hpp): type 12 kept, 11 reordered, 10 with 8 ids per
// ReadOptions::accept_hex_as_cell_type_10, others skipped with a note; ids in range, finite
// coordinates. String arrays are skipped with a note, dataset FieldData is ignored with one.
// Every problem throws Error(Format, "file:line: <DataArray 'name'>: problem"), naming the
// byte offset for appended data.
#pragma once
#include <string>
#include <string_view>

#include "core/io/mesh_io_types.hpp"

namespace hxs {

/// `file` names the input in messages; `bytes` is its whole content.
ReadResult read_vtu(const std::string& file, std::string_view bytes, const ReadOptions& options);

}  // namespace hxs
