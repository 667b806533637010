# CTest driver for dpmFoam. The executables are built by ../Allwmake (wmake);
# this file only registers them:
#   - every GoogleTest executable in platforms/$WM_OPTIONS/tests
#   - every tutorial, run cut short by tutorials/Alltest -case <name>
#   - every script tests/scripts/*Test (setup, case-level bad input)
#   - validation.seedHopper.test, validation.monoHopper.test (tests/validation)
cmake_minimum_required(VERSION 3.16)
project(dpmFoamTests NONE)
enable_testing()

set(DPMFOAM_DIR "${CMAKE_CURRENT_SOURCE_DIR}/..")
if(NOT DEFINED ENV{WM_OPTIONS})
    message(FATAL_ERROR "source etc/bashrc first (WM_OPTIONS not set)")
endif()
set(testBin "${DPMFOAM_DIR}/platforms/$ENV{WM_OPTIONS}/tests")

file(GLOB unitTests "${testBin}/*Test")
if(NOT unitTests)
    message(FATAL_ERROR "no unit-test executables in ${testBin}: run ./Allwmake")
endif()
# One CTest entry per GoogleTest case (listed by the executable itself)
foreach(exe ${unitTests})
    get_filename_component(name "${exe}" NAME)
    execute_process(COMMAND "${exe}" --gtest_list_tests
        OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${exe} --gtest_list_tests failed")
    endif()
    string(REPLACE "\n" ";" lines "${listing}")
    set(suite "")
    foreach(line ${lines})
        if(line MATCHES "^([^ #][^ ]*)\\.")
            set(suite "${CMAKE_MATCH_1}")
        elseif(line MATCHES "^  ([^ #]+)")
            set(case "${CMAKE_MATCH_1}")
            add_test(NAME ${name}.${suite}.${case}
                COMMAND "${exe}" --gtest_filter=${suite}.${case})
            set_tests_properties(${name}.${suite}.${case} PROPERTIES TIMEOUT 600)
        endif()
    endforeach()
endforeach()

file(GLOB scriptTests "${DPMFOAM_DIR}/tests/scripts/*Test")
foreach(script ${scriptTests})
    get_filename_component(name "${script}" NAME)
    add_test(NAME script.${name} COMMAND "${script}")
    set_tests_properties(script.${name} PROPERTIES TIMEOUT 900)
endforeach()

file(GLOB tutorialDirs LIST_DIRECTORIES true "${DPMFOAM_DIR}/tutorials/*")
foreach(dir ${tutorialDirs})
    if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/Allrun")
        get_filename_component(name "${dir}" NAME)
        add_test(NAME tutorial.${name}
            COMMAND "${DPMFOAM_DIR}/tutorials/Alltest" "${name}")
        set_tests_properties(tutorial.${name} PROPERTIES TIMEOUT 900)
        # And on two processors (the tutorials that support -parallel)
        file(READ "${dir}/Allrun" allrun)
        if(allrun MATCHES "-parallel" OR allrun MATCHES "runBidisperse")
            add_test(NAME tutorial.${name}.parallel
                COMMAND "${DPMFOAM_DIR}/tutorials/Alltest" -parallel "${name}")
            set_tests_properties(tutorial.${name}.parallel PROPERTIES TIMEOUT 900)
        endif()
    endif()
endforeach()

# Coupled verification cases (gas coupling), each run and checked
file(GLOB coupledDirs LIST_DIRECTORIES true "${DPMFOAM_DIR}/tests/coupled/*")
foreach(dir ${coupledDirs})
    if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/check.py")
        get_filename_component(name "${dir}" NAME)
        add_test(NAME coupled.${name}
            COMMAND "${DPMFOAM_DIR}/tests/coupled/runCase" "${name}")
        set_tests_properties(coupled.${name} PROPERTIES TIMEOUT 900)
    endif()
endforeach()

# Parallel cases (mpirun --oversubscribe, 1, 2 and 4 processors), each run
# and checked by its own scripts
file(GLOB parallelDirs LIST_DIRECTORIES true "${DPMFOAM_DIR}/tests/parallel/*")
foreach(dir ${parallelDirs})
    if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/check.py")
        get_filename_component(name "${dir}" NAME)
        add_test(NAME parallel.${name}
            COMMAND "${DPMFOAM_DIR}/tests/parallel/runCase" "${name}")
        set_tests_properties(parallel.${name} PROPERTIES TIMEOUT 1200)
    endif()
endforeach()

# The machinery of the seed-hopper study (validation/Allrun seedHopper
# -test): interrupted and continued runs, replicate seeds, post-processing
add_test(NAME validation.seedHopper.test
    COMMAND "${DPMFOAM_DIR}/tests/validation/seedHopperTest")
set_tests_properties(validation.seedHopper.test PROPERTIES TIMEOUT 1200)

# The monodisperse verification hopper's driver (validation/Allrun
# monoHopper -test): replicate seeds, finished runs skipped, the gathered
# curves, cost and criteria
add_test(NAME validation.monoHopper.test
    COMMAND "${DPMFOAM_DIR}/tests/validation/monoHopperTest")
set_tests_properties(validation.monoHopper.test PROPERTIES TIMEOUT 900)
