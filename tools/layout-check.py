#!/usr/bin/env python3
"""Size limits of the source layout (docs/architecture.md: small files with one job).

Checks two facts and prints every violation:
  (a) no function in study/ is longer than MAX_FUNCTION_LINES, counted from the first line of its
      signature to the line of its closing brace (lambdas and local classes inside a function count
      toward it; functions in anonymous or named namespaces and member functions defined in a class
      count on their own);
  (b) no folder holds more than MAX_FOLDER_FILES source files (.cpp and .h) directly inside it.
Exits 1 if there is a violation, else 0. Run from the repository root: python3 tools/layout-check.py
Python standard library only.
"""
import os, re, sys

MAX_FUNCTION_LINES = 120
MAX_FOLDER_FILES = 30
FUNCTION_ROOTS = ["study"]
SOURCE_EXT = (".cpp", ".h")
# Keywords whose brace opens a scope that holds declarations, not a function body.
SCOPE_KEYWORDS = re.compile(r"\b(namespace|class|struct|union|enum)\b")


def strip_code(text):
    """Blanks comments, string and character literals and preprocessor lines, keeping every newline,
    so that braces and parentheses left in the text are code and line numbers stay right."""
    out = []
    i, n = 0, len(text)
    at_line_start = True
    while i < n:
        c = text[i]
        if at_line_start and c == "#":  # preprocessor line, with its backslash continuations
            while i < n and text[i] != "\n":
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append("\n"); i += 2; continue
                i += 1
            continue
        if c == "\n":
            out.append(c); i += 1; at_line_start = True; continue
        if c in " \t\r\f\v":
            out.append(c); i += 1; continue
        at_line_start = False
        if text.startswith("//", i):
            while i < n and text[i] != "\n": i += 1
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j)); i = j; continue
        m = re.match(r'(?:u8|u|U|L)?R"([^(\s]{0,16})\(', text[i:i + 24])
        if m and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            end = text.find(")" + m.group(1) + '"', i + m.end())
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(' ""' + "\n" * text.count("\n", i, j)); i = j; continue
        if c == '"' or (c == "'" and not is_digit_separator(text, i)):
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c); i = j + 1; continue
        out.append(c); i += 1
    return "".join(out)


def is_digit_separator(text, i):
    """True if the ' at i separates digits of a number (1'000), not a character literal."""
    j = i
    while j > 0 and (text[j - 1].isalnum() or text[j - 1] in "_'."):
        j -= 1
    return j < i and text[j].isdigit()


def name_of(header):
    """The function's name: the identifier (with its qualifiers) before the first top-level '('."""
    depth = 0
    for k, ch in enumerate(header):
        if ch == "<": depth += 1
        elif ch == ">": depth = max(0, depth - 1)
        elif ch == "(":
            m = re.search(r"((?:[A-Za-z_~][\w]*\s*::\s*)*(?:operator\s*\S+?|[A-Za-z_~]\w*))\s*$", header[:k])
            return re.sub(r"\s+", "", m.group(1)) if m else header[:k].split()[-1:] or "?"
    return "?"


def functions(code):
    """Yields (name, first line, last line) of every brace block at declaration scope (file,
    namespace or class scope) that is not itself a scope: function bodies and brace initializers."""
    line_of = [0] * (len(code) + 1)
    line = 1
    for k, ch in enumerate(code):
        line_of[k] = line
        if ch == "\n": line += 1
    line_of[len(code)] = line
    stmt_start = None  # index of the first character of the current declaration
    paren = 0
    scopes = []  # one entry per open declaration scope
    i, n = 0, len(code)
    while i < n:
        ch = code[i]
        if ch in " \t\r\n\f\v":
            i += 1; continue
        if stmt_start is None and ch not in ";{}":
            stmt_start = i
        if ch in "([":
            paren += 1
        elif ch in ")]":
            paren = max(0, paren - 1)
        elif ch == ";" and paren == 0:
            stmt_start = None
        elif ch == "}" and paren == 0:
            if scopes: scopes.pop()
            stmt_start = None
        elif ch == "{" and paren == 0:
            header = code[stmt_start:i] if stmt_start is not None else ""
            if SCOPE_KEYWORDS.search(header.split("(")[0]) or re.match(r'\s*extern\s+""\s*$', header):
                scopes.append(header); stmt_start = None; i += 1; continue
            depth, j = 1, i + 1
            while j < n and depth:
                if code[j] == "{": depth += 1
                elif code[j] == "}": depth -= 1
                j += 1
            start = stmt_start if stmt_start is not None else i
            yield name_of(header), line_of[start], line_of[j - 1]
            # A brace initializer (int x{0};) or a lambda assigned at namespace scope ends at ';'.
            stmt_start = None
            i = j; continue
        i += 1


def source_files(root):
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith(".") and not (dirpath == "." and d.startswith("build")))
        yield dirpath, sorted(f for f in filenames if f.endswith(SOURCE_EXT))


def main():
    violations = []
    for root in FUNCTION_ROOTS:
        for dirpath, files in source_files(root):
            for f in files:
                path = os.path.join(dirpath, f)
                with open(path, encoding="utf-8") as fh:
                    code = strip_code(fh.read())
                for name, first, last in functions(code):
                    length = last - first + 1
                    if length > MAX_FUNCTION_LINES:
                        violations.append(f"{path}:{first}: function {name} is {length} lines (limit {MAX_FUNCTION_LINES})")
    for dirpath, files in source_files("."):
        if len(files) > MAX_FOLDER_FILES:
            violations.append(f"{os.path.normpath(dirpath)}/: {len(files)} source files (.cpp, .h) directly inside (limit {MAX_FOLDER_FILES})")
    for v in violations: print(v)
    print(f"layout violations: {len(violations)}")
    return 1 if violations else 0


if __name__ == "__main__":
    sys.exit(main())
