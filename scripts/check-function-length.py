#!/usr/bin/env python3
"""Fails if a function body is longer than the limit (issue 18: 80 lines; tests included
since issue 43).

A brace counter, not a parser: a '{' whose preceding text ends in ')' (with const,
noexcept, override or a trailing return type after it) and that is not an if/for/while/
switch/catch opens a function, unless it is inside one already (a lambda's lines count
for the function around it). Strings, character literals and comments are blanked first.
clang-tidy's readability-function-size (.clang-tidy) says the same with a real parser:
scripts/tidy.sh.

  scripts/check-function-length.py [LIMIT]
"""
import re
import subprocess
import sys

SIGNATURE_END = re.compile(
    r"\)\s*(const)?\s*(noexcept)?\s*(override|final)?\s*(->\s*[\w:<>,\s*&]+)?\s*$")
CONTROL = re.compile(r"\b(if|for|while|switch|catch)\s*\(")


def blank(line, in_comment):
    """The line without strings, character literals and comments; and whether a /* */
    comment is still open at its end."""
    out = ""
    i = 0
    while i < len(line):
        if in_comment:
            end = line.find("*/", i)
            if end < 0:
                return out, True
            i, in_comment = end + 2, False
        elif line.startswith("//", i):
            break
        elif line.startswith("/*", i):
            in_comment, i = True, i + 2
        elif line[i] in "\"'":
            quote, i = line[i], i + 1
            while i < len(line) and line[i] != quote:
                i += 2 if line[i] == "\\" else 1
            out, i = out + quote + quote, i + 1
        else:
            out, i = out + line[i], i + 1
    return out, in_comment


def long_functions(path, limit):
    stack, previous, in_comment = [], "", False
    with open(path, encoding="utf-8") as file:
        for number, raw in enumerate(file, 1):
            code, in_comment = blank(raw.rstrip("\n"), in_comment)
            for column, char in enumerate(code):
                if char == "{":
                    before = (previous + " " + code[:column]).strip()
                    opens = (SIGNATURE_END.search(before) and not CONTROL.search(code[:column])
                             and not any(kind == "function" for kind, _ in stack))
                    stack.append(("function" if opens else "block", number))
                elif char == "}" and stack:
                    kind, start = stack.pop()
                    if kind == "function" and number - start + 1 > limit:
                        yield start, number - start + 1
            if code.strip():
                previous = code.strip()


def main():
    limit = int(sys.argv[1]) if len(sys.argv) > 1 else 80
    files = subprocess.run(["git", "ls-files", "*.cpp", "*.hpp", "*.cc", "*.h"], check=True,
                           capture_output=True, text=True).stdout.split()
    found = [(path, start, length) for path in files
             for start, length in long_functions(path, limit)]
    for path, start, length in found:
        print(f"{path}:{start}: a function of {length} lines (limit {limit})")
    if found:
        print("split it into named steps (docs/architecture.md, STYLE.md)")
        return 1
    print(f"function length ok: none over {limit} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
