# The fault-injection suite and the soak: real coordinator and worker processes in network
# namespaces (needs root; skipped otherwise). Label "faults": the full suite
# (tests/faults/run-faults.sh); label "unit": a bounded subset with short faults for CI.
add_library(ribfarm_fault_farm STATIC
  NetnsTopology.cpp NetnsFarm.cpp FarmCommands.cpp FarmLedger.cpp FaultReport.cpp ReferenceFrames.cpp)
target_link_libraries(ribfarm_fault_farm PUBLIC ribfarm_test_farm ribfarm_farmclient PkgConfig::OIIO SQLite::SQLite3)
ribfarm_warnings(ribfarm_fault_farm)
# Farms of several coordinators on one PostgreSQL database (a server of the farm's own).
if(RIBFARM_POSTGRESQL)
  target_link_libraries(ribfarm_fault_farm PUBLIC ribfarm_test_postgres)
endif()

add_executable(fault_tests fault_tests.cpp)
target_link_libraries(fault_tests PRIVATE ribfarm_fault_farm GTest::gtest_main)
target_compile_definitions(fault_tests PRIVATE RIBFARM_BINARY_DIR="${PROJECT_BINARY_DIR}")
ribfarm_warnings(fault_tests)

# One ctest entry per case, so cases run in parallel and each has its own time limit.
set(fault_cases
  WorkerSigkillAtRandomMoments WorkerSigstopPastLeaseThenSigcont WorkerPartitionedThenHealed
  PacketLossOnAWorkersLink CoordinatorSigkillMidJobThenRestart CoordinatorDiskFullPausesThenResumes
  CorruptedWorkerBlobCacheIsRefetched)
if(RIBFARM_POSTGRESQL)
  # Two coordinators on one PostgreSQL database (a server of the case's own, on TCP in a host
  # of its own): the leader killed, the leader cut off from the database, the database killed.
  list(APPEND fault_cases LeaderSigkillMidJobStandbyLeads LeaderPartitionedFromPostgresql PostgresqlSigkillMidJobThenRestart)
endif()
foreach(case ${fault_cases})
  add_test(NAME faults.${case} COMMAND fault_tests --gtest_filter=FaultSuite.${case})
  set_tests_properties(faults.${case} PROPERTIES LABELS faults TIMEOUT 600
    ENVIRONMENT "RIBFARM_FAULTS_KILLS=5;RIBFARM_FAULTS_PARTITION_S=30;RIBFARM_FAULTS_FRAMES=24")
endforeach()
# CI (under AddressSanitizer, so the renders are slower): every case with fewer kills, a 5 s
# partition, 6 frames.
set(ci_cases ${fault_cases})
foreach(case ${ci_cases})
  add_test(NAME faults.ci.${case} COMMAND fault_tests --gtest_filter=FaultSuite.${case})
  set_tests_properties(faults.ci.${case} PROPERTIES LABELS unit TIMEOUT 300
    ENVIRONMENT "RIBFARM_FAULTS_KILLS=2;RIBFARM_FAULTS_PARTITION_S=5;RIBFARM_FAULTS_FRAMES=6")
endforeach()

# The soak: many small jobs from several clients while workers come and go.
add_executable(faults_soak soak.cpp)
target_link_libraries(faults_soak PRIVATE ribfarm_fault_farm CLI11::CLI11)
target_compile_definitions(faults_soak PRIVATE RIBFARM_BINARY_DIR="${PROJECT_BINARY_DIR}")
ribfarm_warnings(faults_soak)
add_test(NAME faults.soak COMMAND faults_soak --minutes 15)
set_tests_properties(faults.soak PROPERTIES LABELS faults TIMEOUT 1500 SKIP_RETURN_CODE 77)
add_test(NAME faults.ci.soak COMMAND faults_soak --minutes 0.5)
set_tests_properties(faults.ci.soak PROPERTIES LABELS unit TIMEOUT 300 SKIP_RETURN_CODE 77)
