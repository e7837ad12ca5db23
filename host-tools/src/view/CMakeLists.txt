# suitkf view: the HTTP server, the JSON API and the tracks it serves (host only).
find_package(Threads REQUIRED)

# The page as served: host-tools/web copied next to three.js, which comes from the npm registry
# at build time (the repository does not commit node_modules) so that the page needs no network
# when it runs.
set(SUITKF_THREE_VERSION "0.187.0" CACHE STRING "three.js version the view page uses (npm)")
set(view_web_dir ${CMAKE_BINARY_DIR}/host-tools/web)
set(view_npm_dir ${CMAKE_BINARY_DIR}/host-tools/web-npm)
find_program(SUITKF_NPM npm)

add_library(suitkf_view STATIC
  joint_ranges.cpp
  log_track.cpp
  bvh_track.cpp
  view_json.cpp
  http_message.cpp
  http_server.cpp
  live_feed.cpp
  view_app.cpp
)
add_library(suitkf::view ALIAS suitkf_view)
target_include_directories(suitkf_view PUBLIC ${PROJECT_SOURCE_DIR}/host-tools/include)
target_link_libraries(suitkf_view PUBLIC suitkf::log suitkf::metrics suitkf::bvh Threads::Threads)
target_compile_definitions(suitkf_view PUBLIC
  SUITKF_VIEW_WEB_DIR="${view_web_dir}"
  SUITKF_VIEW_FIGURES_DIR="${PROJECT_SOURCE_DIR}/docs/figures")

# Live viewing needs the logger's transports.
if(TARGET suitkf::logger)
  add_library(suitkf_view_live STATIC live_link.cpp)
  add_library(suitkf::view_live ALIAS suitkf_view_live)
  target_link_libraries(suitkf_view_live PUBLIC suitkf::view suitkf::logger)
endif()

set(view_page_files index.html view.css view.js kinematics.js)
set(view_page_outputs "")
foreach(f ${view_page_files})
  add_custom_command(OUTPUT ${view_web_dir}/${f}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${view_web_dir}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/host-tools/web/${f}
            ${view_web_dir}/${f}
    DEPENDS ${PROJECT_SOURCE_DIR}/host-tools/web/${f}
    VERBATIM)
  list(APPEND view_page_outputs ${view_web_dir}/${f})
endforeach()
add_custom_command(OUTPUT ${view_web_dir}/three.stamp
  COMMAND ${CMAKE_COMMAND} -DNPM=${SUITKF_NPM} -DNPM_DIR=${view_npm_dir} -DOUT=${view_web_dir}
          -DVERSION=${SUITKF_THREE_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/fetch_three.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fetch_three.cmake
  COMMENT "three.js ${SUITKF_THREE_VERSION} for the view page, from the npm registry"
  VERBATIM)
add_custom_target(suitkf_view_web ALL DEPENDS ${view_page_outputs} ${view_web_dir}/three.stamp)
add_dependencies(suitkf_view suitkf_view_web)
