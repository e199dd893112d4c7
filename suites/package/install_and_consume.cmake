# Installs BUILD_DIR into WORK_DIR/prefix, builds CONSUMER_DIR against it in WORK_DIR/consumer and
# runs it; then runs the installed `ttdyn` from WORK_DIR/elsewhere (outside the source and build
# trees) and checks that it read the installed data. Any step that fails stops the test with its
# output.
set(prefix "${WORK_DIR}/prefix")
set(consumer "${WORK_DIR}/consumer")
set(elsewhere "${WORK_DIR}/elsewhere")
file(REMOVE_RECURSE "${prefix}" "${elsewhere}")
file(MAKE_DIRECTORY "${elsewhere}")

function(step what)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${elsewhere}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc}): ${ARGN}\n--- stdout ---\n${out}\n--- stderr ---\n${err}")
  endif()
  set(step_output "${out}${err}" PARENT_SCOPE)
endfunction()

function(expect what regex)
  if(NOT step_output MATCHES "${regex}")
    message(FATAL_ERROR "${what}: output does not match /${regex}/\n--- output ---\n${step_output}")
  endif()
endfunction()

step("install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(f lib/cmake/ttdyn/ttdynConfig.cmake lib/cmake/ttdyn/ttdynConfigVersion.cmake
          include/model/contact/hertz.hpp include/tools/harness/run/run_case.hpp bin/ttdyn
          share/ttdyn/reference/data/params/crh380a.toml
          share/ttdyn/suites/cases/VTM-rigid-tangent-quick.toml)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()

set(configure "${CMAKE_COMMAND}" -S "${CONSUMER_DIR}" -B "${consumer}" -G "${GENERATOR}"
    "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
if(LAUNCHER)
  list(APPEND configure "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif()
step("configure the consumer" ${configure})
step("build the consumer" "${CMAKE_COMMAND}" --build "${consumer}")
step("run the consumer" "${consumer}/one_car")
message(STATUS "one_car:\n${step_output}")
expect("one_car" "data: ${prefix}/share/ttdyn/reference/data\n")
expect("one_car" "static wheel load ws1: L [0-9.]+ N")
expect("one_car" "t = [0-9.]+ s: ws1 left wheel load [0-9.]+ N")
expect("one_car" "one_car: ok")

# The installed command, run from a folder outside both trees: its parameter sets come from the
# prefix (params names the file), and a quick case runs to completion.
step("installed ttdyn params" "${prefix}/bin/ttdyn" params
     "${prefix}/share/ttdyn/suites/cases/H0-quarter-car.toml")
expect("installed ttdyn params" "${prefix}/share/ttdyn/reference/data/params/quarter-car-h0.toml")
step("installed ttdyn run" "${prefix}/bin/ttdyn" run
     "${prefix}/share/ttdyn/suites/cases/H0-quarter-car.toml" --out h0)
file(READ "${elsewhere}/h0/run.toml" run_toml)
if(NOT run_toml MATCHES "complete = true\n")
  message(FATAL_ERROR "installed ttdyn run: ${elsewhere}/h0/run.toml is not complete:\n${run_toml}")
endif()
message(STATUS "installed ttdyn ran H0-quarter-car in ${elsewhere}/h0")
