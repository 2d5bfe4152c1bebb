"""The command blocks of the project's pages, as a user copies them: Markdown code blocks
(fenced by ``` or indented by four spaces after a blank line) and reStructuredText
``.. code-block::`` directives (with their language and ``:caption:``).

A Block is (language, caption, lines, skip): the language is "" when a page does not say; a
block captioned with a file name (RST ``:caption: in.toner``, Markdown ```` ```lammps
title="in.minimal" ````) is a file the page asks the user to write, not commands to run; a
Markdown block marked ``skip="why"`` is one the page's test does not run, for the reason
given (a placeholder path the reader fills in)."""
import re
from collections import namedtuple

Block = namedtuple("Block", "language caption lines skip", defaults=("",))
_ATTRIBUTE = re.compile(r'(\w+)="([^"]*)"')

_DIRECTIVE = re.compile(r"^\.\. (?:code-block|code|sourcecode)::\s*(\S*)\s*$")


def markdown_blocks(text):
    """The code blocks of a Markdown text, blank lines removed."""
    blocks, lines, k = [], text.splitlines(), 0
    while k < len(lines):
        if lines[k].startswith("```"):
            info = lines[k][3:].strip()
            language = info.split()[0] if info else ""
            attributes = dict(_ATTRIBUTE.findall(info))
            end = next(e for e in range(k + 1, len(lines)) if lines[e].startswith("```"))
            blocks.append(Block(language, attributes.get("title", ""), lines[k + 1:end],
                                attributes.get("skip", "")))
            k = end + 1
        elif lines[k].startswith("    ") and (k == 0 or not lines[k - 1].strip()):
            block = []
            while k < len(lines) and (lines[k].startswith("    ") or not lines[k].strip()):
                block.append(lines[k][4:])
                k += 1
            blocks.append(Block("", "", block))
        else:
            k += 1
    return [b._replace(lines=[line for line in b.lines if line.strip()])
            for b in blocks if any(line.strip() for line in b.lines)]


def rst_blocks(text):
    """The ``.. code-block::`` directives of an RST text, in order, with their options
    (``:caption:``) read and their body dedented; blank lines inside a body are kept."""
    blocks, lines, k = [], text.splitlines(), 0
    while k < len(lines):
        m = _DIRECTIVE.match(lines[k])
        if not m:
            k += 1
            continue
        language, caption, k = m.group(1), "", k + 1
        while k < len(lines) and re.match(r"^\s+:\w+:", lines[k]):
            option = lines[k].strip()
            if option.startswith(":caption:"):
                caption = option[len(":caption:"):].strip()
            k += 1
        body = []
        while k < len(lines) and (not lines[k].strip() or lines[k].startswith(" ")):
            body.append(lines[k])
            k += 1
        while body and not body[-1].strip():
            body.pop()
        indent = min((len(b) - len(b.lstrip()) for b in body if b.strip()), default=0)
        blocks.append(Block(language, caption, [b[indent:] for b in body]))
    return [b for b in blocks if any(line.strip() for line in b.lines)]


def page_blocks(path):
    """The blocks of a README (.md) or docs page (.rst)."""
    text = open(path).read()
    return rst_blocks(text) if str(path).endswith(".rst") else markdown_blocks(text)
