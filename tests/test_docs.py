"""The README and docs/ are written for users, about the project: the set-up commands first,
links that resolve inside the repository, and no development history (sessions, first-person
notes, issue numbers, the papers by a nickname)."""

from __future__ import annotations

import re

import pytest

from tests.conftest import ROOT

DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]

# what a development log says and a user guide does not; `cosim session` and a keyboard
# session are the product, so only the diary's phrases are looked for
HISTORY = [
    (
        re.compile(r"\b(this|previous|last|next|earlier|later) session\b", re.I),
        "a session",
    ),
    (re.compile(r"\bsession (of|on) 20\d\d\b", re.I), "a session"),
    (re.compile(r"\bI\b"), "first person"),
    (re.compile(r"\b(we|our|ours|us|my)\b", re.I), "first person"),
    (re.compile(r"(?<![\w&/])#\d+\b"), "an issue number"),
    (re.compile(r"\bissue \d+\b", re.I), "an issue number"),
    (re.compile(r"\bseed [12]\b|\bseeds/", re.I), "a paper by a nickname"),
    (re.compile(r"\.\./shared\b"), "a link outside the repository"),
]


def _prose(text: str) -> str:
    """The text without fenced code blocks and inline code (commands may say `--seed 3`)."""
    text = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)
    return re.sub(r"`[^`\n]*`", "``", text)


@pytest.mark.parametrize("path", DOCS, ids=lambda p: p.name)
def test_no_development_history(path):
    found = []
    for n, line in enumerate(_prose(path.read_text()).splitlines(), start=1):
        for pattern, what in HISTORY:
            m = pattern.search(line)
            if m:
                found.append(f"{path.name}:{n}: {what}: {m.group(0)!r} in {line.strip()[:90]!r}")
    assert not found, "\n".join(found)


def test_history_patterns_catch_what_they_are_for():
    diary = [
        "In this session the limiter was rewritten.",
        "I measured 3.1 ms.",
        "We tried a smaller step.",
        "as fixed in #17",
        "seed 2's Figure 13",
        "see ../shared/DESIGN.md",
    ]
    fine = [
        "`cosim session` flies in real time; a keyboard session is recorded.",
        "The pilot's variability comes from the run's seed.",
        "The inertial frame's a_I is rotated by R_IS.",
        "10 µs a frame",
    ]
    for line in diary:
        assert any(p.search(_prose(line)) for p, _ in HISTORY), line
    for line in fine:
        assert not any(p.search(_prose(line)) for p, _ in HISTORY), line


def test_readme_starts_with_the_two_set_up_commands():
    head = (ROOT / "README.md").read_text().splitlines()[:8]
    assert any(ln.startswith("make campaign") for ln in head), head
    assert any(ln.startswith("make test") for ln in head), head


@pytest.mark.parametrize("path", DOCS, ids=lambda p: p.name)
def test_relative_links_resolve_inside_the_repository(path):
    text = _prose(path.read_text())
    bad = []
    for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text):
        if re.match(r"[a-z]+://", target):
            continue
        resolved = (path.parent / target).resolve()
        if not resolved.is_relative_to(ROOT) or not resolved.exists():
            bad.append(target)
    assert not bad, f"{path.name}: links to {bad}"
