// SPDX-License-Identifier: BSD-3-Clause
// A bounded check of a classic NetCDF header (CDF-1, CDF-2 64-bit offset, CDF-5), the
// container of Exodus II files, before libnetcdf sees the file: libnetcdf trusts the header's
// counts (a corrupted name or attribute length made it allocate and clear gigabytes, hanging
// the read). Every count, name, attribute and variable extent is checked against the bytes
// of the file. Layout: the NetCDF classic format specification (Unidata, "NetCDF Classic and
// 64-bit Offset Format" and CDF-5).
#pragma once
#include <string>
#include <string_view>

namespace hxs {

/// Throws Error(Format, "file: NetCDF header byte N: problem") unless `bytes` starts with a
/// classic NetCDF header whose every declared size fits in the file.
void check_netcdf_classic_header(const std::string& file, std::string_view bytes);

}  // namespace hxs
