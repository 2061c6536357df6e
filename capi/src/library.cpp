// SPDX-License-Identifier: BSD-3-Clause
// Versions, status strings, the thread-local last error, hxs_free.
#include <cstdlib>
#include <string>

#include "guard.hpp"

namespace hxs::capi {
namespace {
thread_local std::string last_error;
}

void set_last_error(const std::string& message) noexcept {
  try {
    last_error = message.empty() ? "unknown error" : message;
  } catch (...) {
    // Out of memory while recording the message: keep the previous one.
  }
}

void fail(hxs::ErrorCode code, const std::string& message) { throw hxs::Error(code, message); }

void copy_string(const std::string& text, char* out, size_t capacity, size_t* out_required) {
  if (!out && !out_required) fail(hxs::ErrorCode::InvalidArgument, "both the output buffer and out_required are NULL");
  const size_t needed = text.size() + 1;
  if (out_required) *out_required = needed;
  if (!out) return;
  if (capacity < needed)
    fail(hxs::ErrorCode::BufferTooSmall,
         "buffer holds " + std::to_string(capacity) + " bytes, " + std::to_string(needed) + " needed");
  std::copy(text.begin(), text.end(), out);
  out[text.size()] = '\0';
}

const char* last_error_text() noexcept { return last_error.c_str(); }

}  // namespace hxs::capi

extern "C" {

int32_t hxs_version(void) { return HXS_VERSION; }
const char* hxs_version_string(void) { return HXS_VERSION_STRING; }
const char* hxs_last_error(void) { return hxs::capi::last_error_text(); }
void hxs_free(void* pointer) { std::free(pointer); }

hxs_status hxs_set_error(hxs_status status, const char* message) {
  hxs::capi::set_last_error(message ? message : "");
  return status;
}

int32_t hxs_has_feature(hxs_feature feature) {
  switch (feature) {
#ifdef HXS_HAVE_VTK
    case HXS_FEATURE_VTU: return 1;
#endif
    case HXS_FEATURE_SURFACES: return 1;  // our own readers, always built
#ifdef HXS_HAVE_EXODUS
    case HXS_FEATURE_EXODUS: return 1;
#endif
#ifdef HXS_HAVE_CGNS
    case HXS_FEATURE_CGNS: return 1;
#endif
#ifdef HXS_HAVE_STUDY_SOLVERS
    case HXS_FEATURE_STUDY_EIGENVALUES: return 1;
#endif
    default: return 0;
  }
}

const char* hxs_status_string(hxs_status status) {
  switch (status) {
    case HXS_OK: return "HXS_OK";
    case HXS_ERROR_INVALID_ARGUMENT: return "HXS_ERROR_INVALID_ARGUMENT";
    case HXS_ERROR_INVALID_HANDLE: return "HXS_ERROR_INVALID_HANDLE";
    case HXS_ERROR_OUT_OF_RANGE: return "HXS_ERROR_OUT_OF_RANGE";
    case HXS_ERROR_BUFFER_TOO_SMALL: return "HXS_ERROR_BUFFER_TOO_SMALL";
    case HXS_ERROR_OUT_OF_MEMORY: return "HXS_ERROR_OUT_OF_MEMORY";
    case HXS_ERROR_INVALID_MESH: return "HXS_ERROR_INVALID_MESH";
    case HXS_ERROR_FORMAT: return "HXS_ERROR_FORMAT";
    case HXS_ERROR_IO: return "HXS_ERROR_IO";
    case HXS_ERROR_NOT_CONVERGED: return "HXS_ERROR_NOT_CONVERGED";
    case HXS_ERROR_UNSUPPORTED: return "HXS_ERROR_UNSUPPORTED";
    case HXS_ERROR_VERSION_MISMATCH: return "HXS_ERROR_VERSION_MISMATCH";
    case HXS_ERROR_CANCELLED: return "HXS_ERROR_CANCELLED";
    case HXS_ERROR_INTERNAL: return "HXS_ERROR_INTERNAL";
    default: return "HXS_ERROR_UNKNOWN";
  }
}

}  // extern "C"
