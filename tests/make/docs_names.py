#!/usr/bin/env python3
"""The names the docs give exist: every `make TARGET` in a Markdown file is a rule of the Makefile,
every path in backticks in a Markdown file or a CMake comment is a file or folder of the tree (or
a program that CMake builds, or a build output that git ignores), and every SPH_ option they name
is one that a CMake file defines (and uses).

    docs_names.py SOURCE_DIR

Placeholders (NAME, N, KERNEL, <x>, *, ...) are not checked. Prints one line per name that does
not exist, and exits 1 if there is any.
"""
import os
import re
import subprocess
import sys

root = os.path.abspath(sys.argv[1])
os.chdir(root)


def tracked_files():
    try:
        out = subprocess.run(["git", "ls-files", "-z"], check=True, capture_output=True).stdout
        return [f for f in out.decode().split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        found = []
        for d, dirs, files in os.walk("."):
            dirs[:] = [x for x in dirs if not (d == "." and (x.startswith("build") or x == ".git"))]
            found += [os.path.relpath(os.path.join(d, f)) for f in files]
        return found


def make_targets():
    """The targets of the Makefile's rule database (make -p; PREBUILT=yes: no package check, and
    -n with the goal `help`, whose recipe only echoes, so that nothing runs)."""
    env = {k: v for k, v in os.environ.items() if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL")}
    out = subprocess.run(["make", "-p", "-n", "PREBUILT=yes", "help"], capture_output=True, text=True,
                         env=env).stdout
    targets = set()
    for line in out.splitlines():
        m = re.match(r"^([^#\t%=:][^=:]*?)\s*&?:(?!=)", line)
        if m:
            targets.update(m.group(1).split())
    return targets


def cmake_programs_and_options(files):
    programs, options = set(), set()
    for f in files:
        if os.path.basename(f) == "CMakeLists.txt" or f.endswith(".cmake"):
            text = open(f, encoding="utf-8", errors="replace").read()
            programs.update(re.findall(r"add_executable\(\s*([A-Za-z0-9_]+)", text))
            options.update(re.findall(r"\boption\(\s*(SPH_[A-Z0-9_]+)", text))
            options.update(re.findall(r"\bset\(\s*(SPH_[A-Z0-9_]+)", text))
    return programs, options


def git_ignored(path):
    r = subprocess.run(["git", "check-ignore", "-q", "--no-index", path], capture_output=True)
    return r.returncode == 0


# A placeholder: a glob, <x>, ${x}, ..., or a word in capitals (NAME, N); a path with a capital
# letter in it is checked, but not reported when missing (caseN_cubic.txt).
PLACEHOLDER = re.compile(r"[*<>{}$?\[\]]|(?<![A-Za-z])[A-Z]+(?![a-z])|\.\.\.|/\.")
PATHLIKE = re.compile(r"^\.{0,2}/?[A-Za-z0-9_.+-]+(/[A-Za-z0-9_.+-]*)+$|^[A-Za-z0-9_+-]+\.(md|txt|tex|cpp|hpp|h|gp|sh|py|in|cmake|mk|pdf|png|json|csv)$")


def path_exists(token, doc_dir, known):
    """known: the tree's files and folders, and the Makefile's targets (the files it makes).
    A bare file name may be any file of that name; a path is from the top or from the doc."""
    token = token.rstrip("/")
    if token.startswith("/"):
        return os.path.exists(token)
    if "/" not in token:
        return token in known["basenames"]
    candidates = [os.path.normpath(token), os.path.normpath(os.path.join(doc_dir, token))]
    if any(c in known["paths"] for c in candidates):
        return True
    for c in candidates:
        if c.startswith("build/bin/"):
            return c[len("build/bin/"):] in known["programs"]
    # A build output folder need not exist yet: git ignores it as a folder (a trailing slash).
    return any(git_ignored(c) or git_ignored(c + "/") for c in candidates if not c.startswith(".."))


def main():
    files = tracked_files()
    files_and_dirs = set(files)
    for f in files:
        d = os.path.dirname(f)
        while d:
            files_and_dirs.add(d)
            d = os.path.dirname(d)
    targets = make_targets()
    programs, options = cmake_programs_and_options(files)
    programs |= {t[len("build/bin/"):] for t in targets if t.startswith("build/bin/")}
    known = {"paths": files_and_dirs | targets, "programs": programs,
             "basenames": {os.path.basename(p) for p in files_and_dirs | targets}}
    problems = []
    checked = {"make targets": 0, "paths": 0, "options": 0}

    for f in files:
        is_md = f.endswith(".md")
        is_cmake = os.path.basename(f) == "CMakeLists.txt" or f.endswith(".cmake")
        if not (is_md or is_cmake):
            continue
        doc_dir = os.path.dirname(f)
        text = open(f, encoding="utf-8", errors="replace").read()
        lines = text.splitlines()
        if is_cmake:  # only the comments
            lines = [l[l.index("#") + 1:] if "#" in l else "" for l in lines]
        in_block = False
        for number, line in enumerate(lines, 1):
            where = f"{f}:{number}"
            if is_md and line.lstrip().startswith("```"):
                in_block = not in_block
                continue
            spans = re.findall(r"`([^`]+)`", line)
            # `make X Y` in a code span or at the start of a line of a code block
            commands = [s for s in spans if s.startswith("make ")]
            if in_block and re.match(r"\s*make\s", line):  # the command ends at a comment or a wide gap
                commands.append(re.split(r"#|\s{2,}", line.strip())[0])
            for command in commands:
                for word in command.split()[1:]:
                    if word.startswith("-") or "=" in word or PLACEHOLDER.search(word):
                        continue
                    if word in ("&&", "||", ";", "|") or word.startswith("#"):
                        break
                    checked["make targets"] += 1
                    if word not in targets:
                        problems.append(f"{where}: `make {word}`: the Makefile has no such target")
            for option in re.findall(r"\bSPH_[A-Z0-9_]+", line):
                checked["options"] += 1
                if option not in options:
                    problems.append(f"{where}: {option}: no CMake file defines this option")
            for span in spans:
                if in_block or " " in span or span.startswith(("-", "http")) or PLACEHOLDER.search(span):
                    continue
                if "::" in span or "(" in span or span.count(".") > 3:
                    continue
                if not PATHLIKE.match(span):
                    continue
                checked["paths"] += 1
                if not path_exists(span, doc_dir, known) and not re.search("[A-Z]", span):
                    problems.append(f"{where}: `{span}`: no such file or folder")
            if is_cmake:  # a comment names paths without backticks: those with a folder and an extension
                for token in re.findall(r"(?<![\w/.<-])((?:[A-Za-z0-9_.-]+/)+[A-Za-z0-9_-]+\.[a-z]{1,5})\b", line):
                    if PLACEHOLDER.search(token):
                        continue
                    checked["paths"] += 1
                    if not path_exists(token, doc_dir, known) and not re.search("[A-Z]", token):
                        problems.append(f"{where}: {token}: no such file")
    # and every option a CMake file defines is used by one
    cmake_text = "\n".join(open(f, encoding="utf-8", errors="replace").read() for f in files
                           if os.path.basename(f) == "CMakeLists.txt" or f.endswith(".cmake"))
    code = "\n".join(l.split("#")[0] for l in cmake_text.splitlines())
    for option in sorted(options):
        uses = len(re.findall(r"\b" + option + r"\b", code)) - len(re.findall(r"\b(?:option|set)\(\s*" + option + r"\b", code))
        if uses < 1:
            problems.append(f"{option}: defined, never used")
    for p in problems:
        print("docs_names: " + p, file=sys.stderr)
    print("docs_names: checked " + ", ".join(f"{n} {k}" for k, n in checked.items())
          + f"; {len(problems)} missing")
    return 1 if problems else 0


sys.exit(main())
