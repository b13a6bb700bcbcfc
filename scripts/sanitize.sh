#!/usr/bin/env bash
# Builds vfsolve with AddressSanitizer + UndefinedBehaviorSanitizer in
# build-asan/ (g++, -DVFSOLVE_SANITIZE=ON: halt at the first report) and runs
# the test suite under it, except the slow end-to-end accuracy runs, which
# exercise no code the rest does not and would take most of CI's budget
# sanitized (they run unsanitized in the normal test command):
#   Shared/*                         the analytic validation cases (tests/test_validation.cpp)
#   Cli.SameDatasetsForAnyThreadCount, Cli.H5pyFindsEverySpecDataset
#                                    two 14 s runs of the seed sphere-in-cube scene each
#   Determinism.*, Assembly.IdenticalForAnyThreadCount
#                                    the same scenes at several thread counts
#                                    (95-130 s each sanitized; bit-identity is a
#                                    property of the unsanitized build anyway)
#   HardPairs.*/tol1e8, HardPairsFlat.*, HardPairs.SphereTouchingADiskWithFinerGrids/*
#                                    the hard scenes at 1e-8, the flat cone, the finer
#                                    touching grid: the same paths as their 1e-6 runs
#                                    (which stay), only deeper (25-275 s each sanitized)
#   HardPairs.TouchingSpheres*ContactAtAPatchCorner/*, HardPairsAt1e6.ParallelCylinders*,
#   HardPairsAt1e6.SphereAtGap1e3BesideACylindersSide
#                                    curved bodies touching or at a thin gap on grids
#                                    (2-5 s unsanitized);
#                                    their paths run in the one-patch and pole-contact
#                                    tests, which stay
#   HardPairsAt1e8.*, HardPairEntries.BallOverAPlateFarCellsTakeTheThirdOrder
#                                    a pipe on a disk's grids and a ball over a plate's at
#                                    1e-8 (2-9 s unsanitized); the same paths run in the
#                                    pipe-on-disk 1e-6 tests and the sphere tests, which stay
#   Saddles/SaddleBox.*/h1_tol1e6, h1_tol1e8, h05_tol1e6
#                                    the saddle box against its reference, 124 s and
#                                    more each sanitized; h1_tol1e4 (20 s) runs the same paths
#   examples.consumer_builds_against_installed_package
#                                    links the installed (sanitized) library into an
#                                    unsanitized program: a build test, run unsanitized
# A sanitizer report fails the test that triggered it (and so this script).
set -euo pipefail
cd "$(dirname "$0")/.."
exclude='^examples\.consumer|^Shared/|^Cli\.SameDatasetsForAnyThreadCount$|^Cli\.H5pyFindsEverySpecDataset$|^Determinism\.|^Assembly\.IdenticalForAnyThreadCount$|^Tolerances/HardPairs\..*/tol1e8( |$)|^HardPairsFlat\.|^Tolerances/HardPairs\.SphereTouchingADiskWithFinerGrids/|^Tolerances/HardPairs\.TouchingSpheres(OneTenTheOther)?ContactAtAPatchCorner/|^HardPairsAt1e6\.ParallelCylinders|^HardPairsAt1e6\.SphereAtGap1e3BesideACylindersSide$|^HardPairsAt1e8\.|^HardPairEntries\.BallOverAPlateFarCellsTakeTheThirdOrder$|^Saddles/SaddleBox\..*/(h1_tol1e6|h1_tol1e8|h05_tol1e6)( |$)'
cmake -S . -B build-asan -DVFSOLVE_SANITIZE=ON
cmake --build build-asan -j2
ctest --test-dir build-asan --output-on-failure -j2 -E "$exclude"
