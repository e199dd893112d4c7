#!/usr/bin/env python3
"""Checks a report page as the browser loaded it (issue 14).

Usage: check_report_page.py INDEX_HTML DOM_HTML SCREENSHOT_PNG FAILING_CASE PASSING_CASE...

INDEX_HTML is the written page (its folder resolves relative links), DOM_HTML the document
the headless browser dumped after loading it, SCREENSHOT_PNG the browser's picture of the page.
Asserts: the summary table leads the page and lists FAILING_CASE first (as failed) and the
passing cases after it; the page's parts come in the order summary, figures, the first claims
table, checks per case;
a failing case's block of check rows is open and a passing one's closed, and the blocks hold
every check the summary counts; every <img> is a PNG that exists and is not of one colour;
every relative href/src exists (a fragment names an element of the page); the screenshot is
not of one colour. Prints each failure and exits 1 when there is any.
"""
import os
import struct
import sys
import urllib.parse
import zlib
from html.parser import HTMLParser


class Page(HTMLParser):
    """What the checks need from the document: links, ids, headings, summary rows, blocks."""

    def __init__(self):
        super().__init__()
        self.links, self.imgs, self.ids, self.order = [], [], set(), []
        self.summary_rows, self.details = [], []
        self._in_summary = False
        self._row = None
        self._cell = None
        self._block = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
            self.order.append(a["id"])
        for key in ("href", "src"):
            if a.get(key) is not None:
                self.links.append(a[key])
        if tag == "img":
            self.imgs.append(a.get("src", ""))
        if tag == "table" and "summary" in (a.get("class") or "").split():
            self._in_summary = True
        if tag == "tr" and self._in_summary:
            self._row = []
        if tag == "td" and self._row is not None:
            self._cell = ""
        if tag == "details":
            self._block = {"id": a.get("id"), "open": "open" in a, "rows": 0}
            self.details.append(self._block)
        if tag == "tr" and self._block is not None:
            self._block["rows"] += 1

    def handle_endtag(self, tag):
        if tag == "td" and self._cell is not None:
            self._row.append(self._cell.strip())
            self._cell = None
        if tag == "tr" and self._row is not None:
            if self._row:  # the header row has <th> cells only
                self.summary_rows.append(self._row)
            self._row = None
        if tag == "table":
            self._in_summary = False
        if tag == "details":
            self._block = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def png_pixels(path):
    """(width, height, set of distinct pixels, stopping at 2) of a non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG (signature)")
    pos, idat, ihdr, palette = 8, b"", None, None
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"PLTE":
            palette = body
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    if ihdr is None:
        raise ValueError("no IHDR chunk")
    width, height, depth, colour, _, _, interlace = ihdr
    if width == 0 or height == 0:
        raise ValueError(f"IHDR gives {width} x {height}")
    if interlace:
        raise ValueError("interlaced PNG: not decoded by this check")
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour]
    bits = channels * depth
    bpp = max(1, bits // 8)
    stride = (width * bits + 7) // 8
    raw = zlib.decompress(idat)
    prev = bytearray(stride)
    seen = set()
    for y in range(height):
        line = raw[y * (stride + 1):(y + 1) * (stride + 1)]
        kind, cur = line[0], bytearray(line[1:])
        for i in range(stride):
            left = cur[i - bpp] if i >= bpp else 0
            up, corner = prev[i], (prev[i - bpp] if i >= bpp else 0)
            cur[i] = (cur[i] + (0, left, up, (left + up) // 2, paeth(left, up, corner))[kind]) & 255
        for x in range(width):
            if bits >= 8:
                px = bytes(cur[x * bpp:(x + 1) * bpp])
            else:  # 1, 2 or 4 bits a pixel, the first in the high bits
                shift = 8 - depth * (x % (8 // depth) + 1)
                px = bytes([(cur[x * depth // 8] >> shift) & ((1 << depth) - 1)])
            if colour == 3 and palette:
                px = palette[px[0] * 3:px[0] * 3 + 3]
            seen.add(px)
        if len(seen) > 1:
            break
        prev = cur
    return width, height, seen


def check_png(path, what, fail):
    try:
        width, height, seen = png_pixels(path)
    except (OSError, ValueError, KeyError, zlib.error) as e:
        fail(f"{what}: {path}: {e}")
        return
    if len(seen) < 2:
        fail(f"{what}: {path}: {width} x {height} pixels of one colour")


def main(argv):
    if len(argv) < 6:
        print(__doc__, file=sys.stderr)
        return 2
    index, dom_file, shot, failing, passing = argv[1], argv[2], argv[3], argv[4], argv[5:]
    problems = []
    fail = problems.append
    page = Page()
    with open(dom_file, encoding="utf-8") as f:
        page.feed(f.read())
    base = os.path.dirname(os.path.abspath(index))

    cases = [row[0] for row in page.summary_rows]
    if not page.summary_rows:
        fail("no summary table (table.summary) with rows in the loaded page")
    else:
        if cases[0] != failing or page.summary_rows[0][-1] != "FAIL":
            fail(f"first summary row is {page.summary_rows[0]}, expected {failing} failed")
        for c in passing:
            row = next((r for r in page.summary_rows if r[0] == c), None)
            if row is None or row[-1] != "pass":
                fail(f"summary row of {c}: {row}, expected a passing row")
        results = [row[-1] for row in page.summary_rows]
        if "FAIL" in results[results.index("pass") if "pass" in results else len(results):]:
            fail(f"a failing case after a passing one in the summary: {cases}")

    expected = ["summary", "figures", "claims-0", "checks"]
    parts = [p for p in page.order if p in expected]
    if parts != expected:
        fail(f"page parts {parts}, expected {', '.join(expected)} in that order")

    for i, row in enumerate(page.summary_rows):
        block = next((d for d in page.details if d["id"] == f"checks-{i}"), None)
        if block is None:
            fail(f"no <details id=checks-{i}> for {row[0]}")
            continue
        if block["open"] != (row[-1] == "FAIL"):
            fail(f"block of {row[0]} is {'open' if block['open'] else 'closed'}")
        rows = max(block["rows"] - 1, 0)  # minus its header row
        if rows != int(row[1]):
            fail(f"block of {row[0]} holds {rows} rows, the summary counts {row[1]}")

    if not page.imgs:
        fail("no <img> on the page (the cases' overlay figures)")
    for src in page.imgs:
        target = os.path.join(base, urllib.parse.unquote(src))
        if os.path.isfile(target):
            check_png(target, f"<img src={src}>", fail)
    for link in page.links:
        parsed = urllib.parse.urlparse(link)
        if parsed.scheme in ("http", "https", "mailto", "data"):
            continue
        if link.startswith("#"):
            if link[1:] not in page.ids:
                fail(f"broken link {link}: no element with that id")
            continue
        path = urllib.parse.unquote(parsed.path)
        target = path if os.path.isabs(path) else os.path.join(base, path)
        if not os.path.exists(target):
            fail(f"broken link {link}: {target} does not exist")
    check_png(shot, "screenshot of the page", fail)

    for p in problems:
        print(f"report page: {p}", file=sys.stderr)
    print(f"report page: {len(page.summary_rows)} summary rows ({', '.join(cases)}), "
          f"{len(page.imgs)} images, {len(page.links)} links, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
