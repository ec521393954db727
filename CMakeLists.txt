cmake_minimum_required(VERSION 3.25)
project(horse
    DESCRIPTION "Herr & McMahon (2001), A galloping horse model, on Simbody"
    LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
    set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
endif()

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HORSE_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)
if(HORSE_SANITIZE)
    # -fno-sanitize-recover: an undefined-behaviour report fails the test.
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Simbody 3.7 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
find_package(Threads REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)

function(horse_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra)
endfunction()

# The controller: plain C, no Simbody, no I/O.
add_library(horse_control STATIC control/controller.c)
target_include_directories(horse_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/control)
target_link_libraries(horse_control PUBLIC m)
horse_warnings(horse_control)

# The model: the only target that sees Simbody. Debian's Simbody 3.7 was built
# without NDEBUG and StateImpl's layout depends on it, so every file here is
# compiled with -UNDEBUG (after the build type's -DNDEBUG); see
# shared notes simbody-on-debian.md. Keep Simbody out of every other target.
add_library(horse_model STATIC model/horse_sim.cpp model/config.c)
target_compile_options(horse_model PRIVATE -UNDEBUG)
target_include_directories(horse_model PUBLIC
    ${CMAKE_CURRENT_SOURCE_DIR}/model ${CMAKE_CURRENT_SOURCE_DIR}/control)
target_link_libraries(horse_model PUBLIC horse_control ${Simbody_LIBRARIES} m)
horse_warnings(horse_model)

# Experiments: gait files, the command line's subcommands, CSV records.
# (List new experiment files here; experiments/horse.c is the executable.)
add_library(horse_experiments STATIC
    experiments/gait_file.c
    experiments/run_csv.c
    experiments/simulate.c
    experiments/bench.c
    experiments/params.c
    experiments/search.c
    experiments/strides.c
    experiments/stability.c
    experiments/check.c
    experiments/cli.c
    experiments/interrupt.c
    experiments/out_file.c
    experiments/run_record.c
    experiments/reference.c
    experiments/phases.c
    experiments/stick_figure.c
    experiments/sequence.c
    experiments/recovery.c
    experiments/disturb.c
    experiments/sweep.c
    experiments/cut.c
    experiments/csv_read.c
    experiments/table.c)
target_include_directories(horse_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/experiments)
target_link_libraries(horse_experiments PUBLIC horse_model PkgConfig::INIH PkgConfig::GSL Threads::Threads m)
horse_warnings(horse_experiments)

add_executable(horse experiments/horse.c)
target_link_libraries(horse PRIVATE horse_experiments)
set_target_properties(horse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
horse_warnings(horse)

# ------------------------------------------------------------------ tests
enable_testing()

function(horse_c_test name source labels timeout)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARGN})
    horse_warnings(${name})
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout})
endfunction()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_controller.c)
    horse_c_test(test_controller tests/test_controller.c "unit;control" 60 horse_control)
endif()

horse_c_test(test_gait_file tests/test_gait_file.c "unit;experiments" 60 horse_experiments)
horse_c_test(test_stability tests/test_stability.c "unit;experiments" 60 horse_experiments)
set_tests_properties(test_gait_file PROPERTIES
    ENVIRONMENT "HORSE_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}")

add_test(NAME test_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_cli.sh $<TARGET_FILE:horse>)
set_tests_properties(test_cli PROPERTIES LABELS "cli" TIMEOUT 300)

add_test(NAME test_figures_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_figures_cli.sh $<TARGET_FILE:horse>)
set_tests_properties(test_figures_cli PROPERTIES LABELS "cli;figures" TIMEOUT 300)

add_test(NAME test_search
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_search.sh $<TARGET_FILE:horse>)
set_tests_properties(test_search PROPERTIES LABELS "cli;search" TIMEOUT 120)

# The committed gait table: each gait passes `horse check` and gallops 60 s.
# The speeds whose gaits are committed; the table's goal is 5.0 5.2 5.6 6.0
# 6.4 6.8 7.2 7.4 7.8 m/s (experiments/gaits.sh).
set(HORSE_GAIT_SPEEDS 5.0 5.2 5.6 6.0)
add_test(NAME test_gaits
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_gaits.sh $<TARGET_FILE:horse>
            ${CMAKE_CURRENT_SOURCE_DIR}/experiments/gaits ${HORSE_GAIT_SPEEDS})
set_tests_properties(test_gaits PROPERTIES LABELS "gaits;physics" TIMEOUT 900)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_physics.c)
    horse_c_test(test_physics tests/test_physics.c "physics;model" 900 horse_experiments)
endif()
