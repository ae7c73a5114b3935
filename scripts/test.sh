#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Set up, build, and run every test (unit, validation, CLI, examples, layering, packaging).
set -euo pipefail
cd "$(dirname "$0")/.."
# doxygen: the API-brief check (tests/docs); the rest comes with the set-up.
source scripts/install_missing.sh
install_missing seakeep-tests doxygen
bash scripts/setup.sh
ctest --preset release
