# SPDX-License-Identifier: Apache-2.0
"""What the plotting-script tests share: the scripts/ folder on the import path (without writing
__pycache__ into the source tree), and a check() that reports every check and fails at finish()."""
import os
import sys

sys.dont_write_bytecode = True
SCRIPTS = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
sys.path.insert(0, SCRIPTS)

failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def finish():
    if failures:
        sys.exit(f"{len(failures)} check(s) failed")
