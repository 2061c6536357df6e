// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/cgns_hdf5_session.hpp"

#include <vector>

#if HXS_HAVE_HDF5
#include <hdf5.h>
#endif

namespace hxs {

#if HXS_HAVE_HDF5

namespace {

void release(hid_t id) {
  while (H5Iis_valid(id) > 0)
    if (H5Idec_ref(id) < 0) break;
}

}  // namespace

CgnsHdf5Session::CgnsHdf5Session() {
  H5E_auto2_t function = nullptr;
  if (H5Eget_auto2(H5E_DEFAULT, &function, &saved_data_) >= 0) {
    saved_function_ = reinterpret_cast<void*>(function);
    saved_ = true;
  }
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

CgnsHdf5Session::~CgnsHdf5Session() {
  if (saved_) H5Eset_auto2(H5E_DEFAULT, reinterpret_cast<H5E_auto2_t>(saved_function_), saved_data_);
}

void CgnsHdf5Session::close_files_left_open(const std::string& path) {
  const ssize_t num_files = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_FILE);
  if (num_files <= 0) return;
  std::vector<hid_t> files(static_cast<size_t>(num_files));
  const ssize_t got = H5Fget_obj_ids(H5F_OBJ_ALL, H5F_OBJ_FILE, files.size(), files.data());
  files.resize(got > 0 ? static_cast<size_t>(got) : 0);
  // Only files opened under our name: a solver's own HDF5 files stay untouched.
  for (const hid_t file : files) {
    const ssize_t length = H5Fget_name(file, nullptr, 0);
    if (length < 0 || static_cast<size_t>(length) != path.size()) continue;
    std::string name(static_cast<size_t>(length) + 1, '\0');
    H5Fget_name(file, name.data(), name.size());
    name.resize(static_cast<size_t>(length));
    if (name != path) continue;
    const unsigned inside = H5F_OBJ_DATASET | H5F_OBJ_GROUP | H5F_OBJ_DATATYPE | H5F_OBJ_ATTR | H5F_OBJ_LOCAL;
    const ssize_t count = H5Fget_obj_count(file, inside);
    std::vector<hid_t> objects(count > 0 ? static_cast<size_t>(count) : 0);
    if (!objects.empty()) H5Fget_obj_ids(file, inside, objects.size(), objects.data());
    for (const hid_t id : objects) release(id);
    release(file);
  }
}

#else

CgnsHdf5Session::CgnsHdf5Session() = default;
CgnsHdf5Session::~CgnsHdf5Session() = default;
void CgnsHdf5Session::close_files_left_open(const std::string&) {}

#endif

}  // namespace hxs
