# SPDX-License-Identifier: BSD-3-Clause
# The metric study of dissertation ch. 7: perturbed datasets (Algorithm 4), correlation and
# Ward clustering, FEM eigenvalues, charts and the written report. The Lanczos file
# (spectra_*.cpp) builds only with Spectra (HXS_HAVE_STUDY_SOLVERS); without it
# fem_eigenvalues() throws Error(Unsupported) and the rest still works. The sparse Cholesky
# factors are Eigen's (MPL-2.0): no CHOLMOD here, so libhexstruct links no GPL code
# (tests/capi/CMakeLists.txt checks its DT_NEEDED entries).
# MPI is not used here: the CLI splits samples over ranks (bindings/cli/mpi_*.cpp).
hxs_add_concept(hxs_study study DEPENDS hxs_core hxs_io hxs_quality)
if(HXS_HAVE_STUDY_SOLVERS)
  target_link_libraries(hxs_study PRIVATE Spectra::Spectra)
  target_compile_definitions(hxs_study PUBLIC HXS_HAVE_STUDY_SOLVERS=1)
else()
  get_target_property(hxs_study_sources hxs_study SOURCES)
  list(FILTER hxs_study_sources EXCLUDE REGEX "/spectra_[^/]*\\.cpp$")
  set_target_properties(hxs_study PROPERTIES SOURCES "${hxs_study_sources}")
endif()
