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
# Which Simbody this is, and whether it was built with NDEBUG, decided from the library
# itself (docs/regression.md, "Which Simbody"). SimTKcommon defines
# CacheEntryInfo::recordPrerequisiteVersions only when built without NDEBUG, as
# Debian's package is; StateImpl's layout differs with it, and model/ must match the
# library or the States it hands out are corrupt. `make deps` builds Debian's source
# with NDEBUG (experiments/scripts/simbody_source.sh) and leaves horse-simbody.txt in
# its prefix, which names it.
foreach(config "" _RELEASE _RELWITHDEBINFO _NONE _DEBUG _MINSIZEREL)
    get_target_property(horse_simtkcommon SimTKcommon IMPORTED_LOCATION${config})
    if(horse_simtkcommon)
        break()
    endif()
endforeach()
find_program(HORSE_NM nm)
if(NOT horse_simtkcommon OR NOT HORSE_NM)
    message(FATAL_ERROR "horse: cannot tell how the Simbody in ${Simbody_DIR} was built "
        "(SimTKcommon's library: '${horse_simtkcommon}', nm: '${HORSE_NM}')")
endif()
execute_process(COMMAND ${HORSE_NM} -D --defined-only ${horse_simtkcommon}
    OUTPUT_VARIABLE horse_symbols RESULT_VARIABLE horse_nm_status)
string(FIND "${horse_symbols}" "CacheEntryInfo" horse_has_cache_info)
if(NOT horse_nm_status EQUAL 0 OR horse_has_cache_info EQUAL -1)
    message(FATAL_ERROR "horse: cannot tell whether ${horse_simtkcommon} was built with "
        "NDEBUG (nm found no SimTK::CacheEntryInfo in it); build against Debian's "
        "libsimbody-dev (make SIMBODY=debian) or the one make deps builds")
endif()
string(FIND "${horse_symbols}" "CacheEntryInfo26recordPrerequisiteVersions" horse_debug_only)
if(horse_debug_only EQUAL -1)
    set(HORSE_SIMBODY_NDEBUG ON)
    set(horse_simbody_kind "Release")
else()
    set(HORSE_SIMBODY_NDEBUG OFF)
    set(horse_simbody_kind "without NDEBUG")
endif()
get_filename_component(horse_simbody_prefix "${Simbody_DIR}/../../.." ABSOLUTE)
execute_process(COMMAND dpkg-query -S ${horse_simtkcommon}
    OUTPUT_VARIABLE horse_dpkg_owner ERROR_QUIET RESULT_VARIABLE horse_dpkg_status)
if(EXISTS ${horse_simbody_prefix}/horse-simbody.txt)
    file(STRINGS ${horse_simbody_prefix}/horse-simbody.txt horse_source REGEX "^source=")
    string(REPLACE "source=" "" horse_source "${horse_source}")
    set(HORSE_SIMBODY_NAME "Simbody ${Simbody_VERSION} (${horse_source}, ${horse_simbody_kind})")
elseif(horse_dpkg_status EQUAL 0 AND horse_dpkg_owner MATCHES "^libsimbody")
    set(HORSE_SIMBODY_NAME "Debian's libsimbody-dev ${Simbody_VERSION} (${horse_simbody_kind})")
else()
    set(HORSE_SIMBODY_NAME "Simbody ${Simbody_VERSION} at ${horse_simbody_prefix} (${horse_simbody_kind})")
endif()
message(STATUS "horse: ${HORSE_SIMBODY_NAME}: ${horse_simtkcommon}")
# What .ci/run and make print of the build.
file(WRITE ${CMAKE_BINARY_DIR}/simbody.txt "${HORSE_SIMBODY_NAME}\n")
find_package(PkgConfig REQUIRED)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
find_package(Threads REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)

option(HORSE_WERROR "Warnings are errors (CI builds so)" OFF)
function(horse_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra $<$<BOOL:${HORSE_WERROR}>:-Werror>)
endfunction()

# The controller: plain C, no Simbody, no I/O.
add_library(horse_control STATIC control/controller.c)
target_include_directories(horse_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/control)
target_link_libraries(horse_control PUBLIC m)
horse_warnings(horse_control)

# The model: the only target that sees Simbody. StateImpl's layout depends on NDEBUG,
# so every file here is compiled as the library was (HORSE_SIMBODY_NDEBUG, found
# above): against Debian's library, built without NDEBUG, with -UNDEBUG (after the
# build type's -DNDEBUG). Keep Simbody out of every other target.
# model/plant.c and model/plant_ground.c (model/plant.h): the engine-neutral
# plant (ground, stops, hold servos, fall test, energy book) that horse_sim.cpp
# and the MuJoCo peer both apply.
add_library(horse_model STATIC model/horse_sim.cpp model/plant.c model/plant_ground.c
    model/config.c model/config_params.c)
if(NOT HORSE_SIMBODY_NDEBUG)
    target_compile_options(horse_model PRIVATE -UNDEBUG)
endif()
target_include_directories(horse_model PUBLIC
    ${CMAKE_CURRENT_SOURCE_DIR}/model ${CMAKE_CURRENT_SOURCE_DIR}/control)
target_link_libraries(horse_model PUBLIC horse_control ${Simbody_LIBRARIES} m)
horse_warnings(horse_model)

# The same horse on MuJoCo (model/horse_mujoco.c, docs/mujoco.md): a second,
# independent engine for cross-checks, plain C. Debian's libmujoco-dev (in
# the Makefile's DEBIAN_PACKAGES, so CI builds it); on by default when found.
# Found by header and library: Debian's mujocoConfig.cmake names
# /usr/include/libqhull_r, which only libqhull-dev provides, and we need
# neither qhull nor OpenGL.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
    set(HORSE_MUJOCO_FOUND ON)
else()
    set(HORSE_MUJOCO_FOUND OFF)
endif()
option(HORSE_WITH_MUJOCO "Build the MuJoCo cross-check engine" ${HORSE_MUJOCO_FOUND})
if(HORSE_WITH_MUJOCO)
    if(NOT HORSE_MUJOCO_FOUND)
        message(FATAL_ERROR "HORSE_WITH_MUJOCO: MuJoCo not found (apt-get install libmujoco-dev)")
    endif()
    add_library(horse_mujoco STATIC model/horse_mujoco.c)
    target_include_directories(horse_mujoco PUBLIC
        ${CMAKE_CURRENT_SOURCE_DIR}/model ${CMAKE_CURRENT_SOURCE_DIR}/control)
    target_include_directories(horse_mujoco PRIVATE ${MUJOCO_INCLUDE_DIR})
    target_link_libraries(horse_mujoco PUBLIC horse_model ${MUJOCO_LIBRARY} Threads::Threads m)
    target_compile_definitions(horse_mujoco PUBLIC HORSE_WITH_MUJOCO=1)
    horse_warnings(horse_mujoco)
endif()

# Periodic orbits and Floquet multipliers (horse orbit, docs/orbit.md): the
# generic multiple-shooting solver (experiments/lib/shooting.c, no Simbody) solves
# its Newton systems with UMFPACK and takes eigenvalues with LAPACKE's dgeev.
# Debian's SuiteSparse has no CMake or pkg-config file: found by header and
# library.
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_library(AMD_LIBRARY amd REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
add_library(horse_shooting STATIC experiments/lib/shooting.c)
target_include_directories(horse_shooting PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/experiments/lib)
target_include_directories(horse_shooting PRIVATE ${UMFPACK_INCLUDE_DIR})
target_link_libraries(horse_shooting PUBLIC
    ${UMFPACK_LIBRARY} ${AMD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY} PkgConfig::LAPACKE m)
horse_warnings(horse_shooting)

# The analysis library (experiments/lib/): gait files, strides, stability,
# recovery, gait and contact metrics, run records, CSV reading, atomic output,
# the stride map and the orbit core, the search's GA, evaluation and
# checkpoints, and horse cut's forked trials. It returns status codes and
# messages to its caller and prints nothing. (List new analysis files here.)
add_library(horse_analysis STATIC
    experiments/lib/gait_file.c
    experiments/lib/run_csv.c
    experiments/lib/search_ga.c
    experiments/lib/search_eval.c
    experiments/lib/search_genes.c
    experiments/lib/search_checkpoint.c
    experiments/lib/search_progress.c
    experiments/lib/search_run.c
    experiments/lib/strides.c
    experiments/lib/stability.c
    experiments/lib/interrupt.c
    experiments/lib/out_file.c
    experiments/lib/run_record.c
    experiments/lib/fork_trials.c
    experiments/lib/reference.c
    experiments/lib/stick_figure.c
    experiments/lib/recovery.c
    experiments/lib/csv_read.c
    experiments/lib/gait_metrics.c
    experiments/lib/contact_metrics.c
    experiments/lib/stride_map.c
    experiments/lib/orbit_core.c
    experiments/lib/family.c
    experiments/lib/continuation.c
    experiments/lib/branch_file.c
    experiments/lib/stride_modes.c
    experiments/lib/param_scan.c)
target_include_directories(horse_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/experiments/lib)
target_link_libraries(horse_analysis PUBLIC horse_model horse_shooting PkgConfig::INIH PkgConfig::GSL
    Threads::Threads m)
if(HORSE_WITH_MUJOCO)
    target_link_libraries(horse_analysis PUBLIC horse_mujoco)
endif()
horse_warnings(horse_analysis)
# Named in the output of horse bench, precision and regress (experiments/lib/gait_metrics.c).
target_compile_definitions(horse_analysis PRIVATE
    HORSE_SIMBODY_NAME="${HORSE_SIMBODY_NAME}" HORSE_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# The command line (experiments/cli/): option parsing and one file per
# subcommand, on the analysis library. (List new subcommands here;
# experiments/cli/horse.c is the executable.)
add_library(horse_cli STATIC
    experiments/cli/cli.c
    experiments/cli/options.c
    experiments/cli/simulate.c
    experiments/cli/bench.c
    experiments/cli/params.c
    experiments/cli/search.c
    experiments/cli/check.c
    experiments/cli/phases.c
    experiments/cli/sequence.c
    experiments/cli/disturb.c
    experiments/cli/sweep.c
    experiments/cli/cut.c
    experiments/cli/table.c
    experiments/cli/precision.c
    experiments/cli/regress.c
    experiments/cli/touchdown.c
    experiments/cli/orbit.c
    experiments/cli/scan.c
    experiments/cli/continuation.c
    experiments/cli/continuation_verify.c
    experiments/cli/gait.c)
target_include_directories(horse_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/experiments/cli)
target_link_libraries(horse_cli PUBLIC horse_analysis)
horse_warnings(horse_cli)

add_executable(horse experiments/cli/horse.c)
target_link_libraries(horse PRIVATE horse_cli)
set_target_properties(horse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
horse_warnings(horse)

# ------------------------------------------------------------------ tests
enable_testing()

# The example a newcomer starts from (examples/one_gallop.c), run as a quick test.
add_executable(one_gallop examples/one_gallop.c)
target_link_libraries(one_gallop PRIVATE horse_analysis)
horse_warnings(one_gallop)
add_test(NAME example_one_gallop
    COMMAND one_gallop ${CMAKE_CURRENT_SOURCE_DIR}/experiments/gaits/soft-neck/gallop-6.8.ini)
set_tests_properties(example_one_gallop PROPERTIES LABELS "example;quick" TIMEOUT 60
    PASS_REGULAR_EXPRESSION "gallop-6.8.ini: 6\\.[0-9]+ m/s over 5 s")

function(horse_c_test name source labels timeout)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARGN})
    horse_warnings(${name})
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout})
endfunction()

horse_c_test(test_controller tests/test_controller.c "unit;control;quick" 60 horse_control)

horse_c_test(test_gait_file tests/test_gait_file.c "unit;experiments;quick" 60 horse_analysis)
horse_c_test(test_stability tests/test_stability.c "unit;experiments;quick" 60 horse_analysis)
horse_c_test(test_touchdown tests/test_touchdown.c "unit;experiments;quick" 60 horse_analysis)
# The mode fit of the simulated multipliers (experiments/lib/stride_modes.h) on
# sequences whose linear map is known.
horse_c_test(test_stride_modes tests/test_stride_modes.c "unit;orbit;quick" 60 horse_analysis)
# The engine-neutral plant (model/plant.h) on hand-made states: no engine runs.
horse_c_test(test_plant tests/test_plant.c "unit;model;quick" 60 horse_model)
set_tests_properties(test_gait_file PROPERTIES
    ENVIRONMENT "HORSE_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}")

add_test(NAME test_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_cli.sh $<TARGET_FILE:horse>)
set_tests_properties(test_cli PROPERTIES LABELS "cli;quick" TIMEOUT 300)
add_test(NAME test_outputs
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_outputs.sh $<TARGET_FILE:horse>)
set_tests_properties(test_outputs PROPERTIES LABELS "cli;quick" TIMEOUT 300)

# experiments/scripts/jobs.sh, the job runner of figures.sh and the scale-out (README,
# "More than one machine"): 2 GNU parallel slots, and a one-node Slurm started and stopped
# by the test (skipped where Slurm is not installed), each byte-identical to a serial run.
add_test(NAME test_jobs
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_jobs.sh local $<TARGET_FILE:horse>)
set_tests_properties(test_jobs PROPERTIES LABELS "cli;quick" TIMEOUT 300)
add_test(NAME test_jobs_slurm
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_jobs.sh slurm $<TARGET_FILE:horse>)
set_tests_properties(test_jobs_slurm PROPERTIES LABELS "cli;slurm" TIMEOUT 300
    SKIP_RETURN_CODE 77)

add_test(NAME test_figures_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_figures_cli.sh $<TARGET_FILE:horse>)
set_tests_properties(test_figures_cli PROPERTIES LABELS "cli;figures" TIMEOUT 300)

add_test(NAME test_search
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_search.sh $<TARGET_FILE:horse>)
set_tests_properties(test_search PROPERTIES LABELS "cli;search" TIMEOUT 600)

# The committed gait tables (docs/search.md): each gait passes `horse check` and
# gallops 60 s. HORSE_TABLE_DIR is the table the figures, the bands, the regression
# reference and test_orbit use: the soft-neck table (the stance neck spring at
# 500 N m/rad, half the paper's), the one fixed set we found that gallops cleanly at
# all nine of the paper's speeds, 5.0-7.8 m/s, with 7.6 m/s on the way
# (experiments/scripts/gaits_soft_neck.sh; experiments/scripts/figure_gaits.sh makes the same choice
# for make figures). The paper-valued table, experiments/gaits (experiments/scripts/gaits.sh),
# lacks 7.8 m/s; test_gaits_paper_neck checks the speeds it has.
set(HORSE_TABLE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/experiments/gaits/soft-neck)
set(HORSE_TABLE_SPEEDS 5.0 5.2 5.6 6.0 6.4 6.8 7.2 7.4 7.6 7.8)
set(HORSE_PAPER_NECK_SPEEDS 5.0 5.2 5.6 6.0 6.4 6.8 7.2 7.4 7.6)
add_test(NAME test_gaits
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_gaits.sh $<TARGET_FILE:horse>
            ${HORSE_TABLE_DIR} ${HORSE_TABLE_SPEEDS})
set_tests_properties(test_gaits PROPERTIES LABELS "gaits;physics" TIMEOUT 2400)
add_test(NAME test_gaits_paper_neck
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_gaits.sh $<TARGET_FILE:horse>
            ${CMAKE_CURRENT_SOURCE_DIR}/experiments/gaits ${HORSE_PAPER_NECK_SPEEDS})
set_tests_properties(test_gaits_paper_neck PROPERTIES LABELS "gaits;physics" TIMEOUT 2400)
# The friction table (experiments/gaits/friction, ground.mu 0.8; its touchdown criteria are
# the bands f_touchdown and f_friction): every gait it holds passes the same checks.
add_test(NAME test_gaits_friction
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_gaits.sh $<TARGET_FILE:horse>
            ${CMAKE_CURRENT_SOURCE_DIR}/experiments/gaits/friction --every)
set_tests_properties(test_gaits_friction PROPERTIES LABELS "gaits;physics" TIMEOUT 2400)

# Numerical regression: every gait of tests/reference/results.csv (make reference
# writes it) reproduces its gait metrics and energy residual (and, checked by
# test_orbit, its largest Floquet multiplier) within the tolerances
# horse regress derived when it wrote the file (experiments/cli/regress.c,
# docs/regression.md). HORSE_REFERENCE_RESULTS and HORSE_REFERENCE_GAITS point it at
# other gaits.
set(HORSE_REFERENCE_RESULTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/reference/results.csv CACHE FILEPATH
    "The results file test_regression checks")
set(HORSE_REFERENCE_GAITS ${HORSE_TABLE_DIR} CACHE PATH
    "Where the gait files of HORSE_REFERENCE_RESULTS are")
add_test(NAME test_regression
    COMMAND $<TARGET_FILE:horse> regress ${HORSE_REFERENCE_RESULTS} --gait-dir ${HORSE_REFERENCE_GAITS}
            --no-orbit)
set_tests_properties(test_regression PROPERTIES LABELS "regression;physics" TIMEOUT 1800)
add_test(NAME test_regress_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_regress_cli.sh $<TARGET_FILE:horse>
            ${CMAKE_CURRENT_SOURCE_DIR} ${HORSE_REFERENCE_GAITS})
set_tests_properties(test_regress_cli PROPERTIES LABELS "cli;regression" TIMEOUT 300)
# The quick label (ctest -L quick, docs/regression.md): what a downstream
# project's CI would run, in under two minutes on two cores: the unit tests,
# bad input and outputs, the physics checks (energy balance, convergence, the
# Coulomb ground) and the regression reference of two gaits.
add_test(NAME test_quick_regression
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_quick_regression.sh $<TARGET_FILE:horse>
            ${HORSE_REFERENCE_RESULTS} ${HORSE_REFERENCE_GAITS} gallop-5.2 gallop-6.8)
set_tests_properties(test_quick_regression PROPERTIES LABELS "quick;regression" TIMEOUT 300)

# Tolerance bands against the paper (tests/test_bands.sh states each band and its
# source). They read the experiments' data in HORSE_BANDS_OUT/data: the script first runs
# experiments/scripts/figures.sh --data-only there, which skips every fresh job, so after
# `make figures` (figures/out) it reruns nothing. test_known_differences checks that
# each difference the script lists as known is still there. A sanitizer build keeps its
# own data, so that its slower binary never replaces the data of make figures.
if(HORSE_SANITIZE)
    set(horse_bands_default ${CMAKE_BINARY_DIR}/bands-out)
else()
    set(horse_bands_default ${CMAKE_CURRENT_SOURCE_DIR}/figures/out)
endif()
set(HORSE_BANDS_OUT ${horse_bands_default} CACHE PATH
    "Where test_bands reads (and makes, when stale) the experiments' data")
foreach(mode bands known_differences)
    if(mode STREQUAL known_differences)
        set(flag --known)
    else()
        set(flag)
    endif()
    add_test(NAME test_${mode}
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_bands.sh ${flag} $<TARGET_FILE:horse>
                ${HORSE_TABLE_DIR} ${HORSE_BANDS_OUT} ${HORSE_TABLE_SPEEDS})
    set_tests_properties(test_${mode} PROPERTIES LABELS "bands;paper" TIMEOUT 4800
        RESOURCE_LOCK horse_bands_out)
endforeach()
set_tests_properties(test_known_differences PROPERTIES DEPENDS test_bands)

horse_c_test(test_physics tests/test_physics.c "physics;model;quick" 900 horse_model)

# MuJoCo against Simbody: mass properties, the response to a known torque,
# and the first strides of a gallop (tests/test_mujoco.c).
if(HORSE_WITH_MUJOCO)
    add_executable(test_mujoco tests/test_mujoco.c)
    target_link_libraries(test_mujoco PRIVATE horse_analysis)
    horse_warnings(test_mujoco)
    add_test(NAME test_mujoco
        COMMAND test_mujoco ${CMAKE_CURRENT_SOURCE_DIR}/experiments/gaits/gallop-5.2.ini)
    set_tests_properties(test_mujoco PROPERTIES LABELS "physics;model;mujoco" TIMEOUT 600)
endif()

# test_shooting: the solver on flows with a known cycle. test_orbit (tests/test_orbit.sh
# states its checks): (a) the reference records a stable cycle for every gait of the
# table; for each gait of HORSE_ORBIT_SPEEDS, (b) the orbit converges with every
# non-trivial multiplier inside the unit circle, (c) a run from its --write-start file
# stays on it, (d) its largest multiplier is the reference file's, (e) a small
# disturbance decays at that multiplier and (f) the Fig. 7 recovery at the soft
# ground's. HORSE_ORBIT_SPEEDS: by default 6.8 m/s, the gait of Fig. 7. At 5.2 and
# 7.8 m/s (b)-(f) pass, but Newton found no period-1 cycle on the soft ground from the
# gait's start (at 1e-8); the table's other multipliers are in
# tests/reference/results.csv (docs/orbit.md).
set(HORSE_ORBIT_SPEEDS 6.8 CACHE STRING "Gait speeds test_orbit converges the orbit of")
horse_c_test(test_shooting tests/test_shooting.c "unit;orbit;quick" 60 horse_shooting)
add_test(NAME test_orbit
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_orbit.sh
            --reference ${CMAKE_CURRENT_SOURCE_DIR}/tests/reference/results.csv $<TARGET_FILE:horse>
            ${HORSE_TABLE_DIR} ${HORSE_ORBIT_SPEEDS})
set_tests_properties(test_orbit PROPERTIES LABELS "gaits;orbit" TIMEOUT 4800)
# horse continue --verify: bad input, --resume on the committed verified points (nothing to
# compute: seconds) and that file's agree column (docs/orbit.md).
add_test(NAME test_continuation_verify
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_continuation_verify.sh $<TARGET_FILE:horse>
            ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_continuation_verify PROPERTIES LABELS "cli;orbit;quick" TIMEOUT 120)

# horse gait: gaits at three speeds between the paper-valued table's (one between 6.4 and
# 6.8 m/s) from its verified branch pass horse check after 5 s and 40 s; a speed where the
# branch is verified unstable (6.3 m/s) is refused (docs/orbit.md, "A gait at any speed").
add_test(NAME test_gait_cmd
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_gait_cmd.sh $<TARGET_FILE:horse>
            ${CMAKE_CURRENT_SOURCE_DIR} 6.3 5.45 5.9 6.7 soft-neck:5.45)
set_tests_properties(test_gait_cmd PROPERTIES LABELS "cli;orbit" TIMEOUT 600)

# The distance slid (docs/figures.md): the model's L_slid against the sampled path.
add_test(NAME test_slid
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_slid.sh $<TARGET_FILE:horse>
            ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_slid PROPERTIES LABELS "physics;model" TIMEOUT 120)

# horse scan: bad input, one value on branch point 10 against horse continue --verify's
# estimate, and the committed stability maps' boundaries and their agreement with the
# crossing scan at k_neck 1000 (docs/orbit.md, "The stability map").
add_test(NAME test_scan
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_scan.sh $<TARGET_FILE:horse>
            ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_scan PROPERTIES LABELS "cli;orbit" TIMEOUT 600)

# The lab (paper/lab/): the answer checker on good, wrong and malformed answers
# (seconds), and the worked solutions run afresh through it against the committed key
# (1-3 minutes on a shared 2-core machine), so the key cannot drift from the gaits.
add_test(NAME test_lab_checker
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_lab.sh checker ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_lab_checker PROPERTIES LABELS "lab;quick" TIMEOUT 60)
add_test(NAME test_lab_solutions
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_lab.sh solutions ${CMAKE_CURRENT_SOURCE_DIR}
            $<TARGET_FILE:horse>)
set_tests_properties(test_lab_solutions PROPERTIES LABELS "lab" TIMEOUT 1200)

# Time limits are for a slow 2-core machine (an Intel Xeon at 2 GHz measured
# about four times the AMD EPYC's time per evaluation): a limit stops a hung test,
# it does not time one (make bench does that).
# ctest -j runs the costliest tests first. A fresh clone has no measured times
# (Testing/Temporary/CTestCostData.txt), so these are the seconds a 2-core
# machine measured: without them the two longest tests start last.
set_tests_properties(test_orbit PROPERTIES COST 330)
set_tests_properties(test_bands PROPERTIES COST 310)
set_tests_properties(test_gaits PROPERTIES COST 180)
set_tests_properties(test_gaits_paper_neck PROPERTIES COST 160)
set_tests_properties(test_gaits_friction PROPERTIES COST 40)
