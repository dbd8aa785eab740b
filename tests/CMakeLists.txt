# Tests mirror the source tree: tests/engine/<module>/<file>_test.cpp tests engine/<module>/<file>.cpp.
add_subdirectory(engine)
add_subdirectory(app)
if(DYRET_BUILD_GUI)
  add_subdirectory(widgets)
endif()

# The Slurm script of packaging/cluster, without Slurm: a real mpirun, a stand-in sbatch.
if(DYRET_WITH_MPI)
  add_test(NAME packaging_cluster_slurm_script
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/cluster/slurm_script_test.sh
                   ${PROJECT_SOURCE_DIR}/packaging/cluster/dyret-campaign.slurm
                   $<TARGET_FILE:dyret-cli> ${MPIEXEC_EXECUTABLE})
  set_tests_properties(packaging_cluster_slurm_script PROPERTIES TIMEOUT 120)
endif()
