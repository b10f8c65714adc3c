#!/usr/bin/env python3
"""Every repository path the documents name exists.

Reads README.md, docs/**/*.md and every other README.md of the tree; takes the targets of Markdown
links (relative to the document's folder) and the path-like words in backticks and in the prose
(relative to the repository root, or to the document's folder for a README that names its own
files). A word is path-like when it holds a '/' and its first part is an entry of the root (or of
the document's folder): `model/src/x.cpp`, `tests/`, `.ci/run`. Left alone: fenced code blocks
(command lines), URLs, globs and braces, placeholders (a part in capitals such as FILE.csv or
NAME.toml that does not exist), `...`, options and the build trees (build/...). Fails naming the
document, the line and the path of each that does not exist.
Usage: doc_paths_test.py [REPO_ROOT]
"""
import os
import re
import subprocess
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                       os.path.join(os.path.dirname(__file__), "..", ".."))
SKIP_DIRS = {".git", "node_modules"}

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
CODE_SPAN = re.compile(r"`([^`]+)`")
BARE = re.compile(r"(?<![\w/.@:-])(\.?[A-Za-z_][\w.+-]*/[\w./+-]*)")
# A part in capitals (FILE.csv, NAME.toml, wheel_X.csv) or of one letter (x.toml).
PLACEHOLDER = re.compile(r"(^|[_.-])[A-Z][A-Z0-9]*([_.-]|$)|^[a-z](\.[\w]+)?$")
TRAILING = ".,;:)'\"!?"
CHECKED = []


def repository_files():
    """The repository's files: git's (tracked, and new ones not ignored) when it can tell, so
    that build trees, empty folders and fuzzers' findings are not the repository's; else the
    folder's files but the build trees."""
    try:
        out = subprocess.run(["git", "-C", ROOT, "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"], check=True, capture_output=True).stdout
        return {f for f in out.decode().split("\0") if f}
    except (OSError, subprocess.CalledProcessError):
        files = set()
        for dirpath, dirnames, filenames in os.walk(ROOT):
            rel = os.path.relpath(dirpath, ROOT)
            dirnames[:] = [d for d in dirnames
                           if d not in SKIP_DIRS and not (rel == "." and d.startswith("build"))]
            files.update(os.path.normpath(os.path.join(rel, f)) for f in filenames)
        return files


FILES = {f for f in repository_files() if os.path.isfile(os.path.join(ROOT, f))}
DIRS = {os.path.dirname(f) for f in FILES}
for d in list(DIRS):
    while d:
        d = os.path.dirname(d)
        DIRS.add(d)


def exists(path):
    """path relative to the root, a file or a folder of the repository."""
    path = os.path.normpath(path).rstrip("/")
    return path in FILES or path in DIRS


def documents():
    return sorted(f for f in FILES if os.path.basename(f) == "README.md"
                  or (f.startswith("docs/") and f.endswith(".md")))


def entries(folder):
    """The names of a folder of the repository (relative to the root; "" for the root)."""
    prefix = folder + "/" if folder else ""
    return {p[len(prefix):].split("/", 1)[0] for p in FILES if p.startswith(prefix)}


def ignored(token):
    return (not token or "://" in token or token.startswith(("-", "~", "$", "<", "/", "#"))
            or any(c in token for c in "*?[]{}<>|=$%@")
            or "..." in token or "…" in token)


def clean(token):
    token = token.split("#", 1)[0]
    token = re.sub(r":\d+(-\d+)?$", "", token.rstrip(TRAILING))
    return token.rstrip(TRAILING)


def placeholder(token):
    return any(PLACEHOLDER.search(part) for part in token.split("/") if part)


def check_word(token, docdir, root_entries, problems, where):
    """A path-like word: relative to the root, or to the document's folder."""
    if ignored(token):
        return
    token = clean(token)
    if "/" not in token or ignored(token):
        return
    first = token.split("/", 1)[0]
    bases = []
    if first in root_entries:
        bases.append("")
    if docdir and first in entries(docdir):
        bases.append(docdir)
    if not bases:
        return
    CHECKED.append(token)
    if any(exists(os.path.join(b, token)) for b in bases):
        return
    if placeholder(token):
        return
    problems.append(f"{where}: {token}")


def check_link(target, docdir, problems, where):
    if ignored(target.split("#", 1)[0]) or target.startswith(("mailto:", "#")):
        return
    target = target.split("#", 1)[0]
    if not target or "://" in target:
        return
    path = os.path.normpath(os.path.join(docdir, target))
    CHECKED.append(path)
    if path.startswith("..") or not exists(path):
        problems.append(f"{where}: {target} (link)")


def check(doc, root_entries, problems):
    docdir = os.path.dirname(doc)
    fenced = False
    with open(os.path.join(ROOT, doc), encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            if line.lstrip().startswith(("```", "~~~")):
                fenced = not fenced
                continue
            if fenced:
                continue
            where = f"{doc}:{n}"
            for m in LINK.finditer(line):
                check_link(m.group(1), docdir, problems, where)
            prose = LINK.sub(" ", line)
            for m in CODE_SPAN.finditer(prose):
                for word in m.group(1).split():
                    check_word(word, docdir, root_entries, problems, where)
            for m in BARE.finditer(CODE_SPAN.sub(" ", prose)):
                check_word(m.group(1), docdir, root_entries, problems, where)


def main():
    root_entries = entries("")
    docs = documents()
    problems = []
    for doc in docs:
        check(doc, root_entries, problems)
    for p in problems:
        print(f"missing path: {p}", file=sys.stderr)
    if problems:
        print(f"{len(problems)} path(s) named in the documents do not exist", file=sys.stderr)
        return 1
    print(f"doc paths: {len(docs)} documents, {len(CHECKED)} paths named, every one exists")
    return 0


if __name__ == "__main__":
    sys.exit(main())
