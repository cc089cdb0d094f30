file(GLOB HAZE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(haze_tests ${HAZE_TEST_SOURCES} ${CMAKE_SOURCE_DIR}/fuzz/harness.cpp)
target_include_directories(haze_tests PRIVATE ${CMAKE_SOURCE_DIR}/fuzz)
target_link_libraries(haze_tests PRIVATE hazelib GTest::gtest GTest::gtest_main)
target_compile_definitions(haze_tests PRIVATE
  HAZE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" HAZE_BINARY="$<TARGET_FILE:haze>")
add_dependencies(haze_tests haze)
include(GoogleTest)
gtest_discover_tests(haze_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
target_include_directories(haze_tests PRIVATE ${OPENVDB_INCLUDE_DIR})
# The gallery page in headless Chromium (installs Debian's chromium when it runs).
add_test(NAME CheckScenesTool COMMAND bash ${CMAKE_SOURCE_DIR}/tests/check_scenes_test.sh
         $<TARGET_FILE:haze>)
add_test(NAME CheckpointCli COMMAND bash ${CMAKE_SOURCE_DIR}/tests/checkpoint_cli_test.sh
         $<TARGET_FILE:haze>)
add_test(NAME GalleryPage COMMAND bash ${CMAKE_SOURCE_DIR}/tests/gallery_page_test.sh)
set_tests_properties(GalleryPage PROPERTIES TIMEOUT 900)
