# libribfarm_server: the coordinator (its parts: scheduler, worker sessions, job book, storage
# pauses, stream intake, state store, job intake, frame assembly, transport); the
# ribfarm-coordinator daemon around it is in ribfarm-coordinator/.
add_library(ribfarm_server STATIC
  Coordinator.cpp
  CoordinatorFetch.cpp
  CoordinatorFinishedJobs.cpp
  CoordinatorFrameInputs.cpp
  CoordinatorRetry.cpp
  CoordinatorStorage.cpp
  CrashReports.cpp
  CurveAuth.cpp
  CoordinatorUnrunnable.cpp
  FrameAssembler.cpp
  FrameDependencies.cpp
  FrameOutputs.cpp
  FrameTiling.cpp
  JobBook.cpp
  JobControls.cpp
  JobIntake.cpp
  JobLimits.cpp
  JobStatusReport.cpp
  JobSubmission.cpp
  JobVideo.cpp
  LeaseTimings.cpp
  MessageLimits.cpp
  OutputRoots.cpp
  Metrics.cpp
  RawRibListener.cpp
  RibPortAccess.cpp
  Scheduler.cpp
  SqliteStateDatabase.cpp
  StateDatabase.cpp
  StateSchema.cpp
  StateStore.cpp
  StoragePause.cpp
  StreamIntake.cpp
  TaskResults.cpp
  TaskStatusReport.cpp
  WorkerSessions.cpp
  WorkStates.cpp
)
target_link_libraries(ribfarm_server PUBLIC ribfarm_proto ribfarm_farm ribfarm_display ribfarm_video SQLite::SQLite3)
if(RIBFARM_POSTGRESQL)
  target_sources(ribfarm_server PRIVATE CoordinatorReplica.cpp LeaderLease.cpp PostgresConnection.cpp
                 PostgresStateDatabase.cpp StandbyEndpoint.cpp)
  target_compile_definitions(ribfarm_server PRIVATE RIBFARM_POSTGRESQL)
  target_link_libraries(ribfarm_server PUBLIC PkgConfig::LIBPQ)
endif()
ribfarm_warnings(ribfarm_server)

add_subdirectory(web)
add_subdirectory(ribfarm-coordinator)

