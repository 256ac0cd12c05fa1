"""Files as bytes (treewright.bt.source): decoded as their author meant, written back byte for byte."""
import codecs

from hypothesis import given
from hypothesis import strategies as st

from treewright.bt import source
from treewright.bt.parse import parse_xml


@given(st.binary(max_size=200))
def test_any_bytes_that_are_read_as_utf8_are_written_back_unchanged(tail):
    data = b"<root>" + tail.replace(b"\x00", b"") + b"</root>"
    src = source.decode(data)
    if src.problem is None:
        assert source.encode(src.text, src.encoding) == data


def test_declared_encodings_are_honoured_and_kept():
    data = '<?xml version="1.0" encoding="windows-1252"?><root a="\u20ac caf\xe9"/>'.encode("cp1252")
    src = source.decode(data)
    assert src.encoding == codecs.lookup("cp1252").name and '"\u20ac caf\xe9"' in src.text
    assert source.encode(src.text, src.encoding) == data
    # a character the encoding lacks (a fix may insert one) becomes a character reference
    assert source.encode(src.text.replace("caf", "\u4e2d"), src.encoding).endswith('&#20013;\xe9"/>'.encode("cp1252"))
    assert source.decode(b'<?xml version="1.0" encoding="no-such-codec"?><a/>').encoding == "utf-8"


def test_invalid_utf8_is_kept_and_parses_as_replacement_characters():
    data = b'<root a="caf\xe9"><!-- \xff --></root>'
    src = source.decode(data)
    assert src.problem is None and source.encode(src.text, src.encoding) == data
    parsed = parse_xml(src.text)
    assert parsed.problem is None and parsed.root.get("a") == "caf\ufffd"
    assert parsed.pos(parsed.root).end_tag.start == src.text.index("</root>")  # offsets unchanged


def test_utf16_and_utf32_are_recognised_with_or_without_a_bom():
    text = "<root/>"
    for codec in ("utf-16", "utf-16-le", "utf-16-be", "utf-32", "utf-32-le", "utf-32-be"):
        src = source.decode(text.encode(codec))
        assert src.text == text and src.problem and "UTF-8 only" in src.problem, codec
        assert source.decode(source.encode(src.text, src.encoding)).text == text
    bom = source.decode(b"\xef\xbb\xbf<root/>")
    assert bom.problem is None and source.encode(bom.text, bom.encoding) == b"\xef\xbb\xbf<root/>"
