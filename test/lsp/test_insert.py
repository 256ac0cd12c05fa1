"""Where a generated tree goes in the document (ide.insert.insertion)."""
from treewright.ide.insert import insertion

GEN = '<?xml version="1.0"?>\n<root BTCPP_format="4" main_tree_to_execute="T">\n<BehaviorTree ID="T">\n  <Sequence>\n    <A/>\n  </Sequence>\n</BehaviorTree>\n</root>\n'


def test_into_a_file_without_root_goes_the_whole_document():
    text = "<!-- Generate: do A -->\n"
    out = insertion(text, len(text), GEN)
    assert out.startswith(text) and '<root BTCPP_format="4" main_tree_to_execute="T">' in out and "<?xml" not in out


def test_into_a_root_go_its_trees_indented_at_the_offset():
    text = '<root BTCPP_format="4">\n  <!-- Generate: do A -->\n  <BehaviorTree ID="Old"><B/></BehaviorTree>\n</root>\n'
    at = text.index("  <BehaviorTree")
    out = insertion(text, at, GEN)
    assert out == (text[:at] + '  <BehaviorTree ID="T">\n    <Sequence>\n      <A/>\n    </Sequence>\n  </BehaviorTree>\n'
                   + text[at:])


def test_offset_outside_root_goes_after_the_root_start_tag():
    text = '<!-- Generate: do A -->\n<root BTCPP_format="4">\n  <BehaviorTree ID="Old"><B/></BehaviorTree>\n</root>\n'
    out = insertion(text, len("<!-- Generate: do A -->\n"), GEN)
    head = '<!-- Generate: do A -->\n<root BTCPP_format="4">\n'
    assert out.startswith(head + '  <BehaviorTree ID="T">\n') and out.endswith('<B/></BehaviorTree>\n</root>\n')


def test_an_unclosed_generated_tree_is_kept_whole():
    gen = '<root BTCPP_format="4">\n<BehaviorTree ID="T">\n  <Sequence>\n    <A/>\n</root>'
    text = '<root BTCPP_format="4">\n  <BehaviorTree ID="Old"><B/></BehaviorTree>\n</root>\n'
    at = text.index("  <BehaviorTree")
    out = insertion(text, at, gen)
    assert '  <BehaviorTree ID="T">\n    <Sequence>\n      <A/>\n' in out and out.count("</root>") == 1
