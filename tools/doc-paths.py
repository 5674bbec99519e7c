#!/usr/bin/env python3
"""Every repository path that README.md and docs/*.md name must exist in `git ls-files`.

A path is a word such as `dem/contact/law.h`, `study/job/dem_job` (a module: its .h or .cpp),
`dem/engine/` (a folder) or `verify/golden/*.out` (a glob: it must match a tracked file), whose
first part is a folder of the repository. A word with a code or document ending (.h .cpp .py
.sh .toml .md) whose first part is not such a folder is taken as written relative to one
(`fuzz/scenario.cpp`) and must end some tracked path, unless it names a result folder that a
run writes (ALLOWED_RESULT_ROOTS). A word starting with ../ is relative to a case file or lies
outside the repository, and is not checked. Prints each missing path with its file and line and
exits 1 if there is one. Run from the repository root: python3 tools/doc-paths.py [FILE...]
(default: README.md and docs/*.md; give other files, e.g. sources, to check their comments).
"""
import fnmatch, glob, re, subprocess, sys

# Folders a command writes, never tracked, so a path under them is not checked: result folders
# (`tribo dem ... --out runs/x`, `results/report.md`, `DIR/...`) and the build trees of the README.
ALLOWED_RESULT_ROOTS = {"runs", "results", "DIR", "OUT", "build", "build-asan"}
CODE_ENDINGS = (".h", ".cpp", ".py", ".sh", ".toml", ".md")

# A run of path characters holding at least one slash; {a,b} and * for globs.
WORD = re.compile(r"(?<![\w./~$-])((?:[\w.*-]+/)+[\w.*{},-]*)")

def expand_braces(pattern):
    m = re.search(r"\{([^{}]*)\}", pattern)
    if not m: return [pattern]
    return [x for alt in m.group(1).split(",")
            for x in expand_braces(pattern[:m.start()] + alt + pattern[m.end():])]

def main():
    files = subprocess.run(["git", "ls-files"], capture_output=True, text=True, check=True).stdout.split()
    tracked = set(files)
    folders = {"/".join(f.split("/")[:i]) for f in files for i in range(1, f.count("/") + 1)}
    roots = {f.split("/")[0] for f in folders}

    def exists(word):
        word = word.rstrip(".,;:")
        first = word.split("/")[0]
        if first in ALLOWED_RESULT_ROOTS or first == "..": return True
        path = word.rstrip("/")
        if first not in roots:
            if not path.endswith(CODE_ENDINGS) or "*" in path: return True  # prose such as PP/PW
            return any(f.endswith("/" + path) for f in files)
        if "*" in path or "{" in path:
            return any(fnmatch.filter(files, p) or fnmatch.filter(folders, p) for p in expand_braces(path))
        return (path in tracked or path in folders
                or (not word.endswith("/") and (path + ".h" in tracked or path + ".cpp" in tracked)))

    missing = []
    for doc in sys.argv[1:] or ["README.md"] + sorted(glob.glob("docs/*.md")):
        for n, line in enumerate(open(doc, encoding="utf-8"), 1):
            for m in WORD.finditer(line):
                if not exists(m.group(1)): missing.append(f"{doc}:{n}: {m.group(1)}")
    for x in missing: print(x)
    print(f"missing paths: {len(missing)}")
    return 1 if missing else 0

if __name__ == "__main__":
    sys.exit(main())
