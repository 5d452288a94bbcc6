# One static library per folder of server/src (DESIGN section 6); data flows one way, and so do the links.
function(smc_folder_library name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(smc_${name} STATIC ${sources})
  target_include_directories(smc_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(smc_${name} PUBLIC ${ARG_DEPS} PRIVATE smc_warnings)
endfunction()

smc_folder_library(core DEPS ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUVC REQUIRED IMPORTED_TARGET libuvc)
smc_folder_library(capture DEPS smc_core ${OpenCV_LIBS} PkgConfig::LIBUVC spdlog::spdlog Threads::Threads)
# TurboJPEG decodes the recordings' MJPEG, at 1/2, 1/4 or 1/8 scale when the processing size asks for it (issue 7).
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
target_link_libraries(smc_capture PUBLIC PkgConfig::TURBOJPEG)
smc_folder_library(stereo DEPS smc_core ${OpenCV_LIBS})
smc_folder_library(segment DEPS smc_stereo)
smc_folder_library(pose DEPS smc_stereo smc_segment Eigen3::Eigen)
smc_folder_library(metrics DEPS smc_pose)
smc_folder_library(pipeline DEPS smc_capture smc_stereo smc_segment smc_pose smc_metrics)
smc_folder_library(synth DEPS smc_capture smc_stereo)
smc_folder_library(calibrate DEPS smc_stereo)
smc_folder_library(eval DEPS smc_pipeline)

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/app/*.cpp)
add_executable(stereomocap ${app_sources})
target_link_libraries(stereomocap PRIVATE smc_pipeline smc_synth smc_eval smc_calibrate CLI11::CLI11 spdlog::spdlog
                                          Threads::Threads smc_warnings)
target_compile_definitions(stereomocap PRIVATE
  SMC_VERSION="${PROJECT_VERSION}"
  SMC_DEFAULT_RECORDING="${PROJECT_SOURCE_DIR}/recordings/sample")

# Live server (issue 3): storage, previews, networking and the REST/WebSocket API. Boost's and SQLite's headers
# come in as system headers (imported targets), so our warning flags do not apply to them.
find_package(SQLite3 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS system)
smc_folder_library(store DEPS smc_core SQLite::SQLite3 nlohmann_json::nlohmann_json spdlog::spdlog Threads::Threads)
smc_folder_library(preview DEPS smc_core ${OpenCV_LIBS})
target_link_libraries(smc_pipeline PUBLIC smc_preview spdlog::spdlog Threads::Threads)
smc_folder_library(net DEPS Boost::headers Boost::system nlohmann_json::nlohmann_json spdlog::spdlog Threads::Threads)
smc_folder_library(api DEPS smc_net smc_store smc_pipeline)
target_link_libraries(stereomocap PRIVATE smc_api smc_store smc_net)
target_compile_definitions(stereomocap PRIVATE SMC_WEB_ROOT="${PROJECT_SOURCE_DIR}/web" SMC_PROTO_DIR="${PROJECT_SOURCE_DIR}/proto")
