"""Batched decoding: row 0 of a K-sample batch is the greedy decode, the pruned head (logits of the
grammar's allowed tokens only) decodes the same tokens as the full head, and sampled rows are
reproducible from the seed and differ from each other."""
import pytest

from treewright.bt.palette import Palette
from treewright.gen import prompts as P
from treewright.gen.backend import get_model
from treewright.gen.decode import decode_batch
from treewright.gen.grammar import GrammarOptions, build_grammar
from treewright.gen.grounding import ground

PAL = ('<root BTCPP_format="4"><TreeNodesModel><Action ID="MoveTo"><input_port name="x" type="double"/>'
       '<input_port name="y" type="double"/></Action><Condition ID="IsFree"/><Action ID="Say">'
       '<input_port name="message" type="std::string"/></Action></TreeNodesModel></root>')


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from tiny import build_tiny_model

    # a random tiny model whose hot samples run to many lengths (test_sampled_rows_stop_...: asserted there)
    d = build_tiny_model(tmp_path_factory.mktemp("tinydec") / "m", seed=3)
    f = tmp_path_factory.mktemp("pal") / "p.xml"
    f.write_text(PAL)
    return get_model(str(d)), Palette.from_files([f])


@pytest.mark.parametrize("desc", ["Go to (1, 2) then (3, 4).", "Say hello, then move to (0,0).", "Check it is free."])
def test_pruned_head_decodes_what_the_full_head_decodes(setup, desc):
    lm, pal = setup
    ebnf = build_grammar(pal, GrammarOptions(max_depth=3, max_children=3), grounding=ground(desc, pal))
    prompt = P.build_prompt(P.PromptParts(desc, pal), lm.prompt_style, lm.tokenizer)
    kw = dict(ebnf=ebnf, max_new_tokens=160, temperature=0.0, seed=0)
    (full,), _ = decode_batch(lm, prompt, k=1, pruned_head=False, **kw)
    (pruned,), _ = decode_batch(lm, prompt, k=1, pruned_head=True, **kw)
    assert full.new_tokens > 5 and pruned.text == full.text and pruned.stop == full.stop


def test_row_zero_of_a_batch_is_the_greedy_decode_and_samples_are_seeded(setup):
    lm, pal = setup
    desc = "Go to (1, 2), say hi and go to (5, 6)."
    ebnf = build_grammar(pal, GrammarOptions(max_depth=3, max_children=4), grounding=ground(desc, pal))
    prompt = P.build_prompt(P.PromptParts(desc, pal), lm.prompt_style, lm.tokenizer)
    kw = dict(ebnf=ebnf, max_new_tokens=160, temperature=1.0)
    (one,), _ = decode_batch(lm, prompt, k=1, seed=0, **kw)
    four, n_prompt = decode_batch(lm, prompt, k=4, seed=3, **kw)
    again, _ = decode_batch(lm, prompt, k=4, seed=3, **kw)
    assert n_prompt > 10 and len(four) == 4
    assert four[0].greedy and four[0].text == one.text  # the greedy row does not depend on the batch
    assert [c.text for c in four] == [c.text for c in again]  # reproducible
    assert len({c.text for c in four[1:]}) > 1  # sampled rows differ


def test_sampled_rows_stop_once_they_are_far_longer_than_the_greedy_tree(setup):
    lm, pal = setup
    desc = "Go to (1, 2), say hi and go to (5, 6)."
    ebnf = build_grammar(pal, GrammarOptions(max_depth=1, max_children=1), grounding=ground(desc, pal))
    prompt = P.build_prompt(P.PromptParts(desc, pal), lm.prompt_style, lm.tokenizer)
    kw = dict(ebnf=ebnf, max_new_tokens=300, temperature=2.0, seed=1)
    capped, _ = decode_batch(lm, prompt, k=6, sample_length_factor=1.25, sample_length_slack=8, **kw)
    free, _ = decode_batch(lm, prompt, k=6, sample_length_factor=None, **kw)
    assert capped[0].stop == "eos" and capped[0].text == free[0].text
    n0 = capped[0].new_tokens
    cap = max(int(1.25 * n0), n0 + 8)
    assert all(c.new_tokens <= cap for c in capped[1:])
    long = [i for i, c in enumerate(free) if c.new_tokens > cap]
    short = [i for i, c in enumerate(free) if c.new_tokens < cap]
    assert long and len(short) > 1  # rows on both sides of the cap (row 0 among the short ones)
    for i in long:  # cut at the cap, as a prefix of the row they would have been
        assert capped[i].stop == "max_tokens" and capped[i].new_tokens == cap and capped[i].stop != free[i].stop
    for i in short:  # rows that end before the cap are not touched
        assert capped[i].text == free[i].text and capped[i].stop == free[i].stop


def test_the_top_control_stays_open_until_the_named_nodes_are_in(setup, tmp_path):
    """A tiny model taught one tree (a Sequence of two MoveTo) closes its Sequence after them; told that IsFree
    must be in the tree, it may not close it at once: the guard holds it open for at most two more children,
    only within the first half of the token budget, and changes nothing when every named node is there."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from tiny import build_tiny_model, memorize

    from treewright.gen.backend import load_model, resolve_model

    lm0, pal = setup
    desc = "Go to (1, 2), say hi and go to (5, 6)."
    prompt = P.build_prompt(P.PromptParts(desc, pal), lm0.prompt_style, lm0.tokenizer)
    tree = ('<root BTCPP_format="4" main_tree_to_execute="MainTree">\n  <BehaviorTree ID="MainTree">\n    <Sequence>\n'
            '      <MoveTo x="1" y="2"/>\n      <MoveTo x="5" y="6"/>\n    </Sequence>\n  </BehaviorTree>\n</root>')
    lm = load_model(resolve_model(str(memorize(build_tiny_model(tmp_path / "m"), tmp_path / "mem", prompt, tree,
                                               steps=300))))
    ebnf = build_grammar(pal, GrammarOptions(max_depth=2, max_children=12), grounding=ground(desc, pal))
    kw = dict(ebnf=ebnf, max_new_tokens=800, temperature=0.0, seed=1)
    (free,), _ = decode_batch(lm, prompt, k=1, **kw)
    (held,), _ = decode_batch(lm, prompt, k=1, cover=["IsFree"], **kw)
    (done,), _ = decode_batch(lm, prompt, k=1, cover=["MoveTo"], **kw)

    def top_children(text):
        from lxml import etree

        top = etree.fromstring(text.encode())[0][0]
        return [c.tag for c in top]
    assert free.text == tree and free.stop == held.stop == "eos"
    held_children = top_children(held.text)
    assert held_children[:2] == ["MoveTo", "MoveTo"] and 3 <= len(held_children) <= 4  # held open, at most 2 holds
    # the guard only acts in the first half of the token budget: with a budget that ends before the Sequence
    # closes, the tree closes where the model closes it
    (short,), _ = decode_batch(lm, prompt, k=1, cover=["IsFree"], **dict(kw, max_new_tokens=free.new_tokens + 2))
    assert short.text == free.text
    assert done.text == free.text  # every named node already there: nothing changes

def test_the_full_head_fallback_decodes_what_the_allowed_rows_decode(setup, monkeypatch):
    """When a step allows more tokens than the head computes row by row, the full head runs and the
    disallowed tokens are masked: the same tokens either way."""
    from treewright.gen import decode as D

    lm, pal = setup
    desc = "Go to (1, 2) then (3, 4)."
    ebnf = build_grammar(pal, GrammarOptions(max_depth=3, max_children=3), grounding=ground(desc, pal))
    prompt = P.build_prompt(P.PromptParts(desc, pal), lm.prompt_style, lm.tokenizer)
    kw = dict(ebnf=ebnf, max_new_tokens=120, temperature=0.0, seed=0)
    (rows,), _ = decode_batch(lm, prompt, k=1, **kw)
    init = D._Head.__init__
    monkeypatch.setattr(D._Head, "__init__", lambda self, model, vocab, max_rows=8192: init(self, model, vocab, max_rows=1))
    (full,), _ = decode_batch(lm, prompt, k=1, **kw)
    assert rows.new_tokens > 5 and full.text == rows.text and full.stop == rows.stop
