// SPDX-License-Identifier: BSD-3-Clause
// What a CGNS call may do to the process through HDF5, undone. libcgns 3.4 switches HDF5's
// automatic error-stack printing off for the whole process when it opens a file (and HDF5
// prints to stderr when it is on), and a cg_open that fails part-way (a corrupt file) leaves
// the HDF5 file open: a leaked descriptor for a solver that runs for days. A library must
// neither print to its caller's stderr nor change the caller's HDF5 settings, so every CGNS
// read and write runs inside one CgnsHdf5Session. Without HDF5 headers (a libcgns built for
// ADF only) the session does nothing.
//
// Left alone: after such a failed open libcgns also leaks an HDF5 property list that HDF5's
// public API cannot enumerate, so HDF5's own exit handler may still say "infinite loop
// closing library" when the process ends; nothing is printed during our calls.
#pragma once
#include <string>

namespace hxs {

class CgnsHdf5Session {
 public:
  /// Saves the calling thread's HDF5 automatic error handler and turns printing off.
  CgnsHdf5Session();
  /// Restores the saved handler (whatever libcgns set meanwhile).
  ~CgnsHdf5Session();
  CgnsHdf5Session(const CgnsHdf5Session&) = delete;
  CgnsHdf5Session& operator=(const CgnsHdf5Session&) = delete;

  /// After a failed cg_open of `path`: closes every HDF5 object still open in a file opened
  /// under that name (libcgns does not, and hands back no file number to cg_close).
  void close_files_left_open(const std::string& path);

 private:
  void* saved_function_ = nullptr;
  void* saved_data_ = nullptr;
  bool saved_ = false;
};

}  // namespace hxs
