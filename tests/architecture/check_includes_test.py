#!/usr/bin/env python3
"""check_includes.py on small trees written here: what it must catch, what
it must let pass."""

import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_includes  # noqa: E402

ORDER = """# Architecture

<!-- layer order begin -->
| module | may use | why here |
|---|---|---|
| `base/` | nothing | the bottom |
| `mid/` | `base/` | above base |
| `side/` | `base/` | beside mid |
| `top/` | `mid/`, `side/` | everything |
| `later/` | `base/` | named before its folder exists |
<!-- layer order end -->
"""


class CheckIncludesTest(unittest.TestCase):

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = self.tmp.name
        self.write(check_includes.ORDER_DOC, ORDER)
        self.write("base/a.h", '#include "absl/status/status.h"\n')
        self.write("mid/b.h", '#include "base/a.h"\n')
        self.write("side/c.cc", '#include "side/c.h"\n#include "base/a.h"\n')
        self.write("top/d.cc", '#include "mid/b.h"\n#include "base/a.h"\n')

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, path, text):
        full = os.path.join(self.root, path)
        os.makedirs(os.path.dirname(full), exist_ok=True)
        with open(full, "w", encoding="utf-8") as f:
            f.write(text)

    def check(self):
        return check_includes.check(self.root)

    def assert_one_problem(self, starting):
        problems = self.check()
        self.assertEqual(len(problems), 1, problems)
        self.assertTrue(problems[0].startswith(starting), problems[0])

    def test_a_tree_that_follows_the_order_passes(self):
        self.assertEqual(self.check(), [])

    def test_an_upward_include_is_named_with_file_and_line(self):
        self.write("mid/b.cc", '#include "mid/b.h"\n\n#include "top/d.h"\n')
        self.assert_one_problem('mid/b.cc:3: #include "top/d.h"')

    def test_a_sibling_not_given_is_refused(self):
        self.write("mid/e.h", '#include "side/c.h"\n')
        self.assert_one_problem('mid/e.h:1: #include "side/c.h"')

    def test_what_a_used_module_may_use_is_allowed(self):
        self.write("top/f.h", '#include "base/a.h"\n#include "side/c.h"\n')
        self.assertEqual(self.check(), [])

    def test_templates_are_read_too(self):
        self.write("base/g.cc.in", '#include "mid/b.h"\n')
        self.assert_one_problem("base/g.cc.in:1:")

    def test_a_folder_of_code_without_a_row_fails(self):
        self.write("extra/h.cc", '#include "base/a.h"\n')
        self.assert_one_problem("extra/: holds C++ code (extra/h.cc)")

    def test_folders_without_code_and_build_trees_are_not_modules(self):
        self.write("docs/notes.md", "text\n")
        self.write("build/CMakeCache.txt", "")
        self.write("build/gen/x.cc", '#include "top/d.h"\n')
        self.write(".hidden/y.cc", '#include "top/d.h"\n')
        self.assertEqual(self.check(), [])

    def test_an_order_that_points_upward_is_refused(self):
        self.write(check_includes.ORDER_DOC,
                   ORDER.replace("| `mid/` | `base/` |", "| `mid/` | `top/` |"))
        with self.assertRaisesRegex(check_includes.OrderError, "top/"):
            self.check()


if __name__ == "__main__":
    unittest.main()
