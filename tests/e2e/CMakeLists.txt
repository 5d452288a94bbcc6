# End-to-end tests: they run the real `stereomocap` binary as a user would and check its outputs. The accuracy
# tests (every synth scenario against the ground truth) are labelled slow, so CI's sanitizer run leaves them out;
# one label only, because gtest_discover_tests splits a list value into separate properties.
foreach(suite cli accuracy)
  add_executable(${suite}_e2e_tests ${suite}_test.cpp run_command.cpp)
  target_link_libraries(${suite}_e2e_tests PRIVATE smc_capture smc_stereo nlohmann_json::nlohmann_json
                                                   GTest::gtest_main GTest::gmock smc_warnings)
  target_include_directories(${suite}_e2e_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${suite}_e2e_tests PRIVATE SMC_BINARY="$<TARGET_FILE:stereomocap>"
                                                        SMC_BUNDLED_RECORDING="${PROJECT_SOURCE_DIR}/recordings/sample")
  add_dependencies(${suite}_e2e_tests stereomocap)
endforeach()
gtest_discover_tests(cli_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 900)
gtest_discover_tests(accuracy_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT 900)

# The live server (issue 3): node's test runner drives `stereomocap serve` on loopback ports; REST responses are
# validated against proto/openapi.yaml and WebSocket messages against proto/ws/*.schema.json (ajv).
find_program(SMC_NODE node)
if(SMC_NODE)
  add_test(NAME server_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/node/run.sh)
  set_tests_properties(server_e2e PROPERTIES LABELS "e2e" TIMEOUT 600 RUN_SERIAL TRUE
    ENVIRONMENT "SMC_BINARY=$<TARGET_FILE:stereomocap>;SMC_PROTO_DIR=${PROJECT_SOURCE_DIR}/proto;SMC_BUNDLED_RECORDING=${PROJECT_SOURCE_DIR}/recordings/sample")
else()
  message(WARNING "node not found: the server end-to-end tests are not registered")
endif()

# Issue 5: cameras, calibration and raw recording on the command line; tests needing a real camera are labelled
# `hardware` and skip themselves where none is attached.
add_executable(camera_e2e_tests camera_cli_test.cpp run_command.cpp)
target_link_libraries(camera_e2e_tests PRIVATE smc_capture nlohmann_json::nlohmann_json GTest::gtest_main GTest::gmock
                                               smc_warnings)
target_include_directories(camera_e2e_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(camera_e2e_tests PRIVATE SMC_BINARY="$<TARGET_FILE:stereomocap>")
add_dependencies(camera_e2e_tests stereomocap)
gtest_discover_tests(camera_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 600)
add_executable(camera_hardware_tests camera_hardware_test.cpp run_command.cpp)
target_link_libraries(camera_hardware_tests PRIVATE smc_capture nlohmann_json::nlohmann_json GTest::gtest_main
                                                    smc_warnings)
target_include_directories(camera_hardware_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(camera_hardware_tests PRIVATE SMC_BINARY="$<TARGET_FILE:stereomocap>")
add_dependencies(camera_hardware_tests stereomocap)
gtest_discover_tests(camera_hardware_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS hardware TIMEOUT 120)
