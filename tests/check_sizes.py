#!/usr/bin/env python3
"""make check-sizes: short files and short functions (the project's style).

Lists every file under src/ and include/ longer than 400 lines and every C
function longer than 80 lines, then prints
"sizes: N files over 400 lines, M functions over 80 lines" and exits 1
when either count is not zero.

A function is found the way the code is written: its definition starts at
column 0 (return type, static or not, possibly over several lines) and its
body's closing brace is a "}" alone at column 0 (or on the line of its
"{", for a body of one line); a brace that closes the body elsewhere is
named too, as off the style, and fails the check. Its length runs from the
definition's first line to that brace, both counted. Struct, enum and
initialiser blocks at column 0 are not functions: their header has no
parameter list closing just before the "{", or an "=" outside parentheses.
Comments and literals are blanked before the header is read, so a brace in
a string or a comment does not count.

Usage: check_sizes.py [TOP] (the source tree's top folder, "." by default).
"""
import os
import re
import sys

FOLDERS = ("src", "include")
MAX_FILE_LINES = 400
MAX_FUNCTION_LINES = 80
C_SUFFIXES = (".c", ".h")

# A comment, a string or a character literal, in the order C reads them.
LEXEME = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'', re.S)


def blank(match):
    """Keeps a lexeme's newlines (so line numbers hold) and nothing else."""
    text = match.group(0)
    if text.startswith("/"):
        return re.sub(r"[^\n]", " ", text)
    return text[0] + re.sub(r"[^\n]", " ", text[1:-1]) + text[-1]


def code_lines(text):
    """The file's lines with comments and literals blanked out."""
    return LEXEME.sub(blank, text).split("\n")


def depth_outside_parens(header, char):
    """Whether char occurs in header outside any parentheses or brackets."""
    depth = 0
    for c in header:
        if c in "([":
            depth += 1
        elif c in ")]":
            depth -= 1
        elif c == char and depth == 0:
            return True
    return False


def is_function_header(header):
    """A definition's text before its "{": ends with a parameter list."""
    header = " ".join(header.split())
    if not header.endswith(")") or "(" not in header:
        return False
    return not depth_outside_parens(header, "=")


def skip_preprocessor(lines, i):
    """The index after a directive and its backslash continuations."""
    while i < len(lines) and lines[i].rstrip().endswith("\\"):
        i += 1
    return i + 1


def read_header(lines, i):
    """From a column-0 line: (index of the line holding "{", text before it),
    or (index of the line ending a declaration, None)."""
    parts = []
    for j in range(i, len(lines)):
        line = lines[j]
        if line.startswith("#"):
            continue
        brace, semi = line.find("{"), line.find(";")
        if brace >= 0 and (semi < 0 or brace < semi):
            parts.append(line[:brace])
            return j, " ".join(parts)
        if semi >= 0:
            return j, None
        parts.append(line)
    return len(lines) - 1, None


def closing_brace(raw, j):
    """The index of the first "}" alone at column 0 from line j on."""
    for k in range(j, len(raw)):
        if raw[k].rstrip() == "}":
            return k
    return None


def matching_brace(lines, j):
    """The index of the line that closes the block opened on line j."""
    depth = 0
    for k in range(j, len(lines)):
        for c in lines[k]:
            if c == "{":
                depth += 1
            elif c == "}":
                depth -= 1
                if depth == 0:
                    return k
    return len(lines) - 1


def function_name(header):
    """The identifier just before the parameter list's opening parenthesis."""
    depth, end = 0, len(header.rstrip())
    for pos in range(end - 1, -1, -1):
        if header[pos] == ")":
            depth += 1
        elif header[pos] == "(":
            depth -= 1
            if depth == 0:
                m = re.search(r"([A-Za-z_][A-Za-z_0-9]*)\s*$", header[:pos])
                return m.group(1) if m else "?"
    return "?"


def functions(path):
    """(name, first line, last line) of each function defined in a C file,
    lines counted from 1; and the notes about braces off the style."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    raw, lines = text.split("\n"), code_lines(text)
    found, notes, i = [], [], 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("#"):
            i = skip_preprocessor(lines, i)
            continue
        if not line or not (line[0].isalpha() or line[0] == "_"):
            i += 1
            continue
        j, header = read_header(lines, i)
        if header is None:
            i = j + 1
            continue
        if not is_function_header(header):
            i = matching_brace(lines, j) + 1
            continue
        name, block_end = function_name(header), matching_brace(lines, j)
        # A body on one line ("{ return x; }") closes where it opens.
        end = j if block_end == j else closing_brace(raw, j)
        if end is None or end != block_end:
            notes.append(f"{path}:{i + 1}: {name}: its closing brace is not a '}}' alone at column 0")
            end = block_end if end is None else end
        found.append((name, i + 1, end + 1))
        i = end + 1
    return found, notes


def source_files(top):
    for folder in FOLDERS:
        for root, dirs, files in os.walk(os.path.join(top, folder)):
            dirs.sort()
            for f in sorted(files):
                yield os.path.join(root, f)


def line_count(path):
    with open(path, "rb") as f:
        return f.read().count(b"\n")


def main():
    top = sys.argv[1] if len(sys.argv) > 1 else "."
    long_files, long_functions, notes, seen = [], [], [], 0
    for path in source_files(top):
        name = os.path.relpath(path, top)
        n = line_count(path)
        if n > MAX_FILE_LINES:
            long_files.append(f"{name}: {n} lines (at most {MAX_FILE_LINES})")
        if not path.endswith(C_SUFFIXES):
            continue
        found, off_style = functions(path)
        seen += len(found)
        notes += [note.replace(path, name, 1) for note in off_style]
        for fn, first, last in found:
            if last - first + 1 > MAX_FUNCTION_LINES:
                long_functions.append(f"{name}:{first}: {fn}: {last - first + 1} lines (at most {MAX_FUNCTION_LINES})")
    if seen == 0:
        print(f"check-sizes: no C functions under {top}/src or {top}/include")
        return 1
    for line in long_files + long_functions + notes:
        print(line)
    print(f"sizes: {len(long_files)} files over {MAX_FILE_LINES} lines, "
          f"{len(long_functions)} functions over {MAX_FUNCTION_LINES} lines")
    return 1 if long_files or long_functions or notes else 0


if __name__ == "__main__":
    sys.exit(main())
