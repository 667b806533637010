# CTest driver for dpmFoam. The executables are built by ../Allwmake (wmake);
# this file only registers them:
#   - every GoogleTest executable in platforms/$WM_OPTIONS/tests
#   - every tutorial, run cut short by tutorials/Alltest -case <name>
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
foreach(exe ${unitTests})
    get_filename_component(name "${exe}" NAME)
    add_test(NAME unit.${name} COMMAND "${exe}" --gtest_brief=1)
    set_tests_properties(unit.${name} PROPERTIES TIMEOUT 600)
endforeach()

file(GLOB tutorialDirs LIST_DIRECTORIES true "${DPMFOAM_DIR}/tutorials/*")
foreach(dir ${tutorialDirs})
    if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/Allrun")
        get_filename_component(name "${dir}" NAME)
        add_test(NAME tutorial.${name}
            COMMAND "${DPMFOAM_DIR}/tutorials/Alltest" "${name}")
        set_tests_properties(tutorial.${name} PROPERTIES TIMEOUT 900)
    endif()
endforeach()
