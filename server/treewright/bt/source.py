"""Behavior tree files as bytes: decoded the way their author meant, written back without a byte lost.

- UTF-8 by default (a BOM stays as the text's first character, so it is written back too);
  an XML declaration naming another encoding (ISO-8859-1, windows-1252, ...) is honoured.
- Bytes that are not valid in that encoding are kept as surrogate escapes: the validator sees a
  replacement character there (tinyxml2, BehaviorTree.CPP's parser, passes such bytes through
  unchecked), and writing the text back restores the original bytes.
- UTF-16 and UTF-32 (a BOM, or the NULs of '<' in those encodings) are decoded, and `problem`
  says that BehaviorTree.CPP cannot read them: tinyxml2 reads UTF-8 only.
- A declaration naming something that is not a text encoding (base64, rot13, zlib, ...), or an
  encoding the bytes are not valid in where its decoder cannot keep them (UTF-7's shift sequences),
  is read as UTF-8, the way tinyxml2 reads every file, and `declared` says so (BT001, at the name).
  So is a declared encoding that would not write the same bytes back (UTF-7 again): a file is never
  rewritten differently from how it was read.
"""
from __future__ import annotations

import codecs
import re
from dataclasses import dataclass, field
from pathlib import Path

from ..atomic import write_bytes

_DECL_ENCODING = re.compile(rb"""\A(?:\xef\xbb\xbf)?\s*<\?xml[^>]*?\bencoding\s*=\s*["']([A-Za-z][A-Za-z0-9._-]*)["']""")
_BOMS = ((codecs.BOM_UTF32_LE, "utf-32"), (codecs.BOM_UTF32_BE, "utf-32"),
         (codecs.BOM_UTF16_LE, "utf-16"), (codecs.BOM_UTF16_BE, "utf-16"))


def _wide_codec(data: bytes) -> str | None:
    """UTF-16 or UTF-32, from a BOM or from the NULs around the first (ASCII) character."""
    for bom, codec in _BOMS:
        if data.startswith(bom):
            return codec
    head = data[:4]
    if len(head) == 4 and head[1:] == b"\0\0\0" and head[0]:
        return "utf-32-le"
    if len(head) == 4 and head[:3] == b"\0\0\0" and head[3]:
        return "utf-32-be"
    if len(head) >= 2 and head[0] and not head[1] and head[0] < 128:
        return "utf-16-le"
    if len(head) >= 2 and not head[0] and head[1] and head[1] < 128:
        return "utf-16-be"
    return None


@dataclass(frozen=True)
class Source:
    text: str
    encoding: str  # a Python codec name, used again to write the text back
    problem: str | None = None  # the file is in an encoding BehaviorTree.CPP cannot read (BT003)
    declared: str | None = None  # the XML declaration names an encoding the file cannot be read in (BT001)
    declared_span: tuple[int, int] | None = None  # where that encoding's name sits in text
    raw: bytes | None = field(default=None, repr=False, compare=False)  # the bytes decoded


_DECL_ENCODING_TEXT = re.compile(r"""\A\ufeff?\s*<\?xml[^>]*?\bencoding\s*=\s*["']([^"']*)["']""")
_AS_UTF8 = "it is read as UTF-8, as BehaviorTree.CPP (tinyxml2) reads every file: declare encoding=\"UTF-8\""


def _utf8(data: bytes, declared: str | None = None) -> Source:
    text = data.decode("utf-8", errors="surrogateescape")
    span = None
    if declared:
        m = _DECL_ENCODING_TEXT.match(text)
        span = (m.start(1), m.end(1)) if m else (0, 0)
    return Source(text, "utf-8", None, declared, span, data)


def decode(data: bytes) -> Source:
    """The text of a file's bytes. Never raises: whatever the bytes or the declaration, a text comes out."""
    codec = _wide_codec(data)
    if codec:
        return Source(data.decode(codec, errors="replace"), codec,
                      f"The file is {codec[:6].upper()} encoded; BehaviorTree.CPP (tinyxml2) reads UTF-8 only: "
                      "save it as UTF-8.", raw=data)
    m = _DECL_ENCODING.match(data)
    if not m:
        return _utf8(data)
    name = m.group(1).decode("ascii")
    try:
        info = codecs.lookup(name)
    except LookupError:
        return _utf8(data)  # an encoding Python does not know: read it as UTF-8, bytes kept
    if not getattr(info, "_is_text_encoding", True):
        return _utf8(data, f'The XML declaration names encoding="{name}", which is not a text encoding '
                           f"(it transforms bytes): {_AS_UTF8}.")
    if info.name == "utf-8":
        return _utf8(data)
    try:
        text = data.decode(info.name, errors="surrogateescape")
    except (UnicodeError, ValueError, LookupError, TypeError) as e:
        if isinstance(e, UnicodeDecodeError):
            return _utf8(data, f"The file is not valid {name} ({e.reason} at byte {e.start}), the encoding "
                               f"its XML declaration names: {_AS_UTF8}.")
        return _utf8(data, f'The XML declaration names encoding="{name}", which cannot read this file: {_AS_UTF8}.')
    try:
        same = encode(text, info.name) == data
    except (UnicodeError, ValueError, LookupError, TypeError):
        same = False
    if not same:  # this codec would not give the same bytes back: read the bytes as tinyxml2 does
        return _utf8(data)
    return Source(text, info.name, raw=data)


def _keep_or_reference(err: UnicodeEncodeError):
    """Encoding error handler: surrogate escapes back to their bytes, other characters the encoding lacks
    (a fix may insert some) as XML character references."""
    chunk = err.object[err.start:err.end]
    if all("\udc80" <= c <= "\udcff" for c in chunk):
        return bytes(ord(c) - 0xDC00 for c in chunk), err.end
    return "".join(f"&#{ord(c)};" for c in chunk), err.end


codecs.register_error("treewright.keep", _keep_or_reference)


def encode(text: str, encoding: str) -> bytes:
    """The bytes to write: the original bytes where the text kept them."""
    return text.encode(encoding, errors="treewright.keep")


def as_utf8(text: str) -> str:
    """The text of a file re-encoded as UTF-8 (BT003's fix): its XML declaration says so too."""
    return re.sub(r"""(<\?xml[^>]*?\bencoding\s*=\s*)(["'])[^"']*\2""", r"\1\2UTF-8\2", text, count=1)


def read(path: str | Path) -> Source:
    """Raises OSError like open()."""
    return decode(Path(path).read_bytes())


def write(path: str | Path, text: str, encoding: str) -> None:
    """Write the text back in its encoding, atomically (treewright.atomic)."""
    write_bytes(path, encode(text, encoding))
