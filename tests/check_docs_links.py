#!/usr/bin/env python3
"""Every relative link in README.md and docs/*.md leads to a file inside the repository:

  check_docs_links.py SOURCE_DIR

- a link `[text](target)` or image `![alt](target)` outside code, whose target is not a URL
  (`scheme:`), must name an existing file or folder, resolved from the page's folder, that lies
  inside SOURCE_DIR;
- its `#anchor`, if any, must be a heading of the page it leads to (on a .md page; `(#anchor)`
  alone is the page itself), by GitHub's rule: lower case, punctuation but `-` and `_` dropped,
  spaces as `-`, a repeated heading numbered `-1`, `-2`, ...;
- no page names a path outside the repository: every `../` path written on it, in code or
  prose, resolved from the page's folder, stays inside SOURCE_DIR (tests/stands_alone_check.sh
  checks the whole tree for the one folder our own checkouts have beside them).

Prints one line per broken link and exits 1 if there is any."""
import pathlib
import re
import sys

LINK = re.compile(r"!?\[[^\]]*\]\(([^()\s]+)\)")
URL = re.compile(r"^[a-z][a-z0-9+.-]*:", re.I)
FENCE = re.compile(r"^\s*```")
CLIMB = re.compile(r"(?<![\w./-])((?:\.\./)+[\w.-]*)")


def prose(text):
    """The page's lines outside fenced blocks, with inline code removed."""
    inside = False
    for number, line in enumerate(text.split("\n"), 1):
        if FENCE.match(line):
            inside = not inside
            continue
        if not inside:
            yield number, re.sub(r"`[^`]*`", "", line)


def anchors(page):
    seen, found = {}, set()
    inside = False
    for line in page.read_text().split("\n"):
        if FENCE.match(line):
            inside = not inside
        m = None if inside else re.match(r"^#{1,6} +(.*?) *#*$", line)
        if not m:
            continue
        slug = re.sub(r"[^\w\- ]", "", m.group(1).replace("`", "").lower()).replace(" ", "-")
        n = seen.get(slug, 0)
        seen[slug] = n + 1
        found.add(slug if n == 0 else f"{slug}-{n}")
    return found


def main():
    source = pathlib.Path(sys.argv[1]).resolve()
    pages = [source / "README.md"] + sorted((source / "docs").glob("*.md"))
    failures, links = [], 0
    for page in pages:
        name = page.relative_to(source).as_posix()
        text = page.read_text()
        for number, line in enumerate(text.split("\n"), 1):
            for path in CLIMB.findall(line):
                dest = (page.parent / path).resolve()
                if dest != source and source not in dest.parents:
                    failures.append(f"{name}:{number}: names {path}, outside the repository")
        for number, line in prose(text):
            for target in LINK.findall(line):
                if URL.match(target):
                    continue
                links += 1
                path, _, anchor = target.partition("#")
                dest = (page.parent / path).resolve() if path else page
                where = f"{name}:{number}: ({target})"
                if dest != source and source not in dest.parents:
                    failures.append(f"{where} leads outside the repository")
                elif not dest.exists():
                    failures.append(f"{where}: no such file")
                elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
                    failures.append(f"{where}: {dest.relative_to(source)} has no heading #{anchor}")
    for f in failures:
        print(f"  - {f}")
    if failures:
        print(f"{len(failures)} broken links in README.md and docs/")
        return 1
    print(f"{links} relative links in {len(pages)} pages resolve inside the repository")
    return 0


if __name__ == "__main__":
    sys.exit(main())
