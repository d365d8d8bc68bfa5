#!/usr/bin/env python3
"""Tests that scripts/check-size bites: on a small source tree it finds a long function and a
long file, excepts a function that is only a table of data, ignores tests/, and fails on a
violation missing from the allowlist and on a listed entry that is no longer a violation."""
import os
import subprocess
import sys
import tempfile

CHECK = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "check-size")


def run(root, allowlist):
    path = os.path.join(root, "allow.txt")
    with open(path, "w") as f:
        f.write(allowlist)
    r = subprocess.run([CHECK, "--root", root, "--allowlist", path], capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def main():
    failures = []

    def expect(cond, what, out):
        if not cond:
            failures.append("%s\n%s" % (what, out))

    with tempfile.TemporaryDirectory() as root:
        comp = os.path.join(root, "comp")
        os.makedirs(comp)
        os.makedirs(os.path.join(root, "tests"))
        open(os.path.join(comp, "CMakeLists.txt"), "w").close()
        open(os.path.join(root, "tests", "CMakeLists.txt"), "w").close()
        body = "".join("  if (x > %d) x -= %d;  // \"{\" in a comment\n" % (i, i) for i in range(85))
        with open(os.path.join(comp, "long.cpp"), "w") as f:
            f.write("int Long::step(int x) {\n" + body + "  return x;\n}\n")
            f.write("int short_one(int x) {\n  return x + 1;\n}\n")
        rows = "".join("    {%d, \"row {%d}\"},\n" % (i, i) for i in range(90))
        with open(os.path.join(comp, "table.cpp"), "w") as f:
            f.write("std::vector<Row> rows() {\n  return {\n" + rows + "  };\n}\n")
        with open(os.path.join(comp, "big.h"), "w") as f:
            f.write("// a long header\n" * 601)
        with open(os.path.join(root, "tests", "long_test.cpp"), "w") as f:
            f.write("void test_it() {\n" + body + "}\n")  # tests are not checked

        rc, out = run(root, "")
        expect(rc == 1, "violations not on the list fail", out)
        expect("comp/long.cpp:1: function Long::step is 88 lines" in out, "names the long function and its length", out)
        expect("comp/big.h: 601 lines" in out, "names the long file", out)
        expect("table.cpp" not in out, "a function that is only a table is excepted", out)
        expect("long_test" not in out and "short_one" not in out, "tests and short functions are not reported", out)

        rc, out = run(root, "function comp/long.cpp Long::step\nfile comp/big.h\n")
        expect(rc == 0, "every violation listed passes", out)

        rc, out = run(root, "function comp/long.cpp Long::step\nfile comp/big.h\nfunction comp/long.cpp short_one\n")
        expect(rc == 1 and "'function comp/long.cpp short_one' is no longer a violation" in out,
               "a listed entry that is no violation fails (the list only shrinks)", out)

        rc, out = run(root, "function comp/long.cpp\n")
        expect(rc == 2 and "allow.txt:1: expected 'function PATH NAME' or 'file PATH'" in out,
               "a malformed allowlist line is bad input naming file and line", out)

    for f in failures:
        print("FAILED:", f)
    print("check_size_test: %d failures" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
