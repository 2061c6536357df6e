# SPDX-License-Identifier: BSD-3-Clause
# The metric study of dissertation ch. 7: perturbed datasets (Algorithm 4), correlation and
# Ward clustering, FEM eigenvalues, charts and the written report. The solver files
# (spectra_*.cpp, cholmod_*.cpp) build only with Spectra and CHOLMOD (HXS_HAVE_STUDY_SOLVERS);
# without them fem_eigenvalues() throws Error(Unsupported) and the rest still works.
# MPI is not used here: the CLI splits samples over ranks (bindings/cli/mpi_*.cpp).
hxs_add_concept(hxs_study study DEPENDS hxs_core hxs_io hxs_quality)
if(HXS_HAVE_STUDY_SOLVERS)
  target_link_libraries(hxs_study PRIVATE Spectra::Spectra ${HXS_CHOLMOD_LIBRARY})
  target_include_directories(hxs_study PRIVATE ${HXS_CHOLMOD_INCLUDE_DIR})
  target_compile_definitions(hxs_study PUBLIC HXS_HAVE_STUDY_SOLVERS=1)
else()
  get_target_property(hxs_study_sources hxs_study SOURCES)
  list(FILTER hxs_study_sources EXCLUDE REGEX "/(spectra|cholmod)_[^/]*\\.cpp$")
  set_target_properties(hxs_study PROPERTIES SOURCES "${hxs_study_sources}")
endif()
