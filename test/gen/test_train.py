"""Training data, LoRA training with checkpoints and resume, adapter save/load, the CLI."""
import json
import re

import pytest

from treewright import ROOT
from treewright.bt.palette import Palette
from treewright.check import check_text
from treewright.cli import main
from treewright.gen import data as D
from treewright.gen.api import GenerationRequest, generate
from treewright.gen.backend import get_model, load_model, resolve_model
from treewright.gen.train import TrainConfig, palette_from_xml, read_log, train, write_record


def _errors(diags):
    return [d for d in diags if int(d.severity) == 1]


def test_synthetic_examples_are_valid_and_varied():
    exs = D.synthetic_examples(150, seed=7)
    assert len(exs) == 150
    for e in exs:
        pal = palette_from_xml(e["palette"])
        _, diags = check_text(e["tree"], pal)
        assert not _errors(diags), (e["tree"], [d.message for d in _errors(diags)])
        used = set(re.findall(r"<([A-Za-z_]\w*)", e["tree"])) - {"root", "BehaviorTree"}
        assert used <= set(pal.nodes)
    tops = {re.findall(r"<(\w+)", e["tree"])[2] for e in exs}
    assert {"Sequence", "Fallback"} <= tops
    assert len({e["description"] for e in exs}) == 150
    assert D.synthetic_examples(20, seed=7) == exs[:20]  # reproducible


def test_btgenbot_set_migrates_to_v4():
    exs, stats = D.btgenbot_examples(max_chars=600)
    assert stats["kept"] > 50 and stats["kept"] == len(exs)
    for e in exs:
        assert 'BTCPP_format="4"' in e["tree"]
        assert "<SequenceStar" not in e["tree"] and "<RetryUntilSuccesful " not in e["tree"]
        _, diags = check_text(e["tree"], palette_from_xml(e["palette"]))
        assert not _errors(diags)


def test_evaluation_tasks_stay_out_of_training_data():
    guard = D.LeakGuard()
    assert len(guard.trees) >= 9 and guard.grams
    exs, stats = D.build_dataset(300, seed=1, btgenbot=True)
    assert not any(guard.leaks(e) for e in exs)
    # the guard does catch a task: its text, or its reference tree, as a training pair
    task = json.loads((ROOT / "tasks" / "t1-navigation" / "task.json").read_text())
    ref = (ROOT / "tasks" / "t1-navigation" / "reference.xml").read_text()
    assert guard.leaks({"description": "Hello. " + task["zero_shot_task"], "tree": "<root/>"})
    assert guard.leaks({"description": "unrelated words here", "tree": ref})


def _check_record_data(rec: dict, guard) -> int:
    """Rebuild a training record's data from what the record names (the data engine's build, or the
    palette-driven set plus BTGenBot indices), compare it with the record's hash, and check that no pair
    leaks an evaluation task; then the same for the adapter it was warm started from. Returns how many
    records were checked."""
    from treewright.gen import dataengine as DE

    s = rec["settings"]
    build = (s.get("data_stats") or {}).get("engine_build")
    if build:
        exs, _ = DE.build(build["n_world"], build["n_palette"], seed=build["seed"], weights=build.get("weights"),
                          phrasing=build.get("phrasing", 1), repairs=build.get("repairs", 0),
                          compose=build.get("compose", 0))
        assert D.data_hash(exs) == rec["data_sha256"] and len(exs) == rec["data"]["examples"]
        assert not any(guard.leaks(e) for e in exs)
    else:  # the first adapter: palette-driven pairs and BTGenBot rows
        syn = D.synthetic_examples(s["data_stats"]["synthetic"], seed=s["seed"])
        assert D.pairs_set_hash(syn) == rec["data"]["synthetic_pairs_set_sha256"]
        raw = json.loads(D.BTGENBOT_SET.read_text())
        used = [{"description": raw[i]["input"], "tree": raw[i]["output"]} for i in rec["data"]["btgenbot_indices"]]
        assert len(syn) + len(used) == rec["data"]["examples"]
        assert not any(guard.leaks(e) for e in syn + used)
    prev = rec.get("init_adapter_record")
    return 1 + (_check_record_data(prev, guard) if prev else 0)


@pytest.mark.parametrize("shipped", ["embedded-adapter", "embedded-mix-adapter"])
def test_the_shipped_adapter_was_trained_without_the_eval_tasks(shipped):
    """The shipped adapters' records (the model's own and its mix adapter) name their data by hash and by
    how it was built; rebuilding the data from the record reproduces that hash, and no rebuilt pair leaks an
    evaluation task. Every adapter each was warm started from (their records are kept inside, down to the
    first one) is checked the same way."""
    d = ROOT / "models" / shipped
    rec = json.loads((d / "record.json").read_text())
    assert (d / "adapter_config.json").is_file() and (d / "loss_curve.png").stat().st_size > 1000
    s = rec["settings"]
    assert (s["r"], s["alpha"], s["dropout"]) == (8, 16, 0.05)
    assert set(s["target_modules"]) == {"q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj"}
    assert s["data_stats"]["engine_build"]  # the shipped one comes from the data engine
    assert _check_record_data(rec, D.LeakGuard()) >= 2  # it and the adapter it started from


def test_train_checkpoint_resume_and_adapter_roundtrip(tiny_model_dir, tmp_path):
    """LoRA on the tiny model: loss goes down, checkpoints resume, the saved adapter
    loads back through the real path and changes the model's output."""
    import torch

    exs = D.synthetic_examples(24, seed=3)
    out = tmp_path / "run"
    lm = load_model(resolve_model(str(tiny_model_dir)))
    cfg = TrainConfig(lr=3e-3, batch_size=4, micro_batch=2, max_steps=4, save_every_s=0.0, val_fraction=0.2, seed=1)
    r1 = train(exs, lm, out, cfg, show_bar=False)
    assert r1["steps"] == 4 and r1["stopped"] == "done"
    log = read_log(out / "train_log.jsonl")
    assert [x["step"] for x in log if "loss" in x] == [1, 2, 3, 4]
    assert log[-1]["val_loss"] < log[0]["val_loss"]
    cks = sorted(p.name for p in (out / "checkpoints").iterdir())
    assert cks == ["step-3", "step-4"]  # keeps the newest two
    # resume: continues from step 4 to 6 with the same data order and optimizer state
    lm2 = load_model(resolve_model(str(tiny_model_dir)))
    cfg.max_steps = 6
    r2 = train(exs, lm2, out, cfg, resume=True, show_bar=False)
    assert r2["steps"] == 6
    steps = [x["step"] for x in read_log(out / "train_log.jsonl") if "loss" in x]
    assert steps == [1, 2, 3, 4, 5, 6]
    rec = write_record(out)
    assert rec["steps_done"] == 6 and (out / "loss_curve.png").stat().st_size > 1000
    # adapter load through resolve_model(..., adapter=...)
    best = out / "best"
    assert (best / "adapter_config.json").is_file()
    base = load_model(resolve_model(str(tiny_model_dir), adapter="none"))
    tuned = load_model(resolve_model(str(tiny_model_dir), adapter=str(best)))
    ids = torch.tensor([[1, 5, 9, 13]])
    with torch.no_grad():
        a = base.model(input_ids=ids).logits
        b = tuned.model(input_ids=ids).logits
    assert not torch.allclose(a, b)
    # loaded through peft for training and inspection, merged into the weights for inference
    raw = load_model(resolve_model(str(tiny_model_dir), adapter=str(best)), merge=False)
    assert type(raw.model).__name__.startswith("Peft") and not type(tuned.model).__name__.startswith("Peft")
    with torch.no_grad():
        assert torch.allclose(raw.model(input_ids=ids).logits, b, atol=1e-5)


def test_memorized_tree_goes_through_static_fix(tiny_model_dir, tmp_path):
    """A tiny model trained to answer with a tree that has an undeclared port:
    unconstrained greedy decoding reproduces it, the paper's static fix removes the port."""
    from tiny import memorize

    from treewright.gen import prompts as P

    pal = palette_from_xml('<root BTCPP_format="4"><TreeNodesModel><Action ID="MoveTo"><input_port name="x"/>'
                           '</Action></TreeNodesModel></root>')
    tree = ('<root BTCPP_format="4"><BehaviorTree ID="MainTree"><Sequence><MoveTo x="1" speed="9"/>'
            '</Sequence></BehaviorTree></root>')
    lm = get_model(str(tiny_model_dir))
    prompt = P.build_prompt(P.PromptParts("Go to one.", pal), lm.prompt_style, lm.tokenizer)
    mem = memorize(tiny_model_dir, tmp_path / "mem", prompt, tree)
    res = generate(GenerationRequest(description="Go to one.", palette=pal, model=str(mem), constrain=False,
                                     repair=0, max_new_tokens=120))
    a = res.attempts[0]
    assert a.raw.strip() == tree and a.stop == "eos"
    assert res.ok and a.errors == 0 and any(f.startswith("BT100") for f in a.fixes)
    assert "speed" not in res.text and "<MoveTo x=\"1\"" in res.text


def test_cli_generate_json_and_output(tiny_model_dir, tmp_path, capsys, typed_palette_file=None):
    pal = tmp_path / "p.xml"
    pal.write_text('<root BTCPP_format="4"><TreeNodesModel><Action ID="Beep"/><Condition ID="Ok"/></TreeNodesModel></root>')
    out = tmp_path / "tree.xml"
    rc = main(["generate", "--description", "Beep until ok.", "--palette", str(pal), "--model", str(tiny_model_dir),
               "--temperature", "1", "--seed", "2", "--max-depth", "3", "--max-children", "3", "-o", str(out), "--json", "-q"])
    j = json.loads(capsys.readouterr().out)
    assert rc == 0 and j["ok"] and out.read_text().strip() == j["tree"].strip()
    assert sum(a["new_tokens"] for a in j["attempts"]) == j["tokens"]["generated"] and "Beep" in j["prompt"]
    assert j["selection"]["of"] == 8 and "candidate" in j["selection"]["reason"]  # default: 8 candidates, one batch
    _, diags = check_text(out.read_text(), Palette.from_files([pal]))
    assert not _errors(diags)
    # usage errors: exit 2 with a message
    assert main(["generate", "--description", "x", "--palette", str(tmp_path / "missing.xml"),
                 "--model", str(tiny_model_dir), "-q"]) == 2
    assert "missing.xml" in capsys.readouterr().err
    assert main(["generate", "--task", "t1-navigation", "--model", str(tmp_path / "nowhere"), "-q"]) == 2


def test_cli_train_builds_data_and_records(tiny_model_dir, tmp_path, capsys):
    out = tmp_path / "run"
    rc = main(["train", "--model", str(tiny_model_dir), "--out", str(out), "--synthetic", "20", "--no-btgenbot",
               "--batch-size", "4", "--micro-batch", "2", "--max-steps", "2", "--save-every", "0", "--val-fraction", "0.1"])
    assert rc == 0
    stats = json.loads((out / "data_stats.json").read_text())
    assert stats["synthetic"] == 20 and len(stats["sha256"]) == 64
    rec = json.loads((out / "record.json").read_text())
    assert rec["steps_done"] == 2 and rec["settings"]["batch_size"] == 4 and rec["data_sha256"] == stats["sha256"]
    assert (out / "best" / "adapter_model.safetensors").is_file()


def test_cli_train_from_the_data_engine_records_a_rebuildable_build(tiny_model_dir, tmp_path, capsys):
    """--engine with a family mix and the second phrasing: the record names the build, and rebuilding it
    from the record gives the trained data's hash; a bad mix is a usage error that names the families."""
    from treewright.gen import dataengine as DE

    out = tmp_path / "run"
    rc = main(["train", "--model", str(tiny_model_dir), "--out", str(out), "--engine", "30", "--synthetic", "4",
               "--engine-weights", "explore=40,skip=0", "--engine-seed", "5", "--phrasing", "2",
               "--repairs", "2", "--compose", "3", "--batch-size", "4", "--micro-batch", "2", "--max-steps", "1", "--save-every", "0", "--val-fraction", "0.1"])
    assert rc == 0
    b = json.loads((out / "record.json").read_text())["settings"]["data_stats"]["engine_build"]
    assert b == {"n_world": 30, "n_palette": 4, "seed": 5, "weights": {"explore": 40.0, "skip": 0.0}, "phrasing": 2,
                 "repairs": 2, "compose": 3}
    exs, _ = DE.build(b["n_world"], b["n_palette"], seed=b["seed"], weights=b["weights"], phrasing=b["phrasing"],
                      repairs=b["repairs"], compose=b["compose"])
    assert D.data_hash(exs) == json.loads((out / "data_stats.json").read_text())["sha256"]
    srcs = [e["source"] for e in D.read_jsonl(out / "data.jsonl")]
    assert sum(s.startswith("engine:explore") for s in srcs) > 15 and not any(s.startswith("engine:skip") for s in srcs)
    kept = json.loads((out / "data_stats.json").read_text())["repairs"]["kept"]
    assert 0 < kept <= 2 and sum(s.startswith("engine-repair:") for s in srcs) == kept
    assert sum(s == "composed" for s in srcs) == 3
    with pytest.raises(SystemExit):
        main(["train", "--out", str(tmp_path / "r2"), "--engine", "5", "--engine-weights", "exploring=2"])
    assert "explore" in capsys.readouterr().err


def test_train_defaults_are_the_papers():
    from treewright.cli import build_parser

    a = build_parser().parse_args(["train", "--out", "x"])
    assert (a.r, a.alpha, a.dropout, a.lr, a.batch_size, a.micro_batch, a.val_fraction) == (8, 16, 0.05, 3e-4, 256, 4, 0.05)
    assert a.targets.split(",") == ["q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj"]
    assert TrainConfig().grad_accum == 64


def test_cli_train_loads_full_precision_layers_whatever_decoding_uses(tiny_model_dir, tmp_path, monkeypatch):
    """Decoding on a bf16 CPU loads the model in bf16 with prepacked linear layers (gen/packed.py), which
    peft cannot wrap and which no gradient goes through: `treewright train` loads fp32 layers itself."""
    from treewright.gen import backend

    monkeypatch.setenv("TREEWRIGHT_QUANTIZE", "bf16")
    backend.clear_cache()
    out = tmp_path / "run"
    rc = main(["train", "--model", str(tiny_model_dir), "--out", str(out), "--synthetic", "8", "--no-btgenbot",
               "--batch-size", "2", "--micro-batch", "2", "--max-steps", "1", "--save-every", "0", "--val-fraction", "0.25"])
    assert rc == 0 and json.loads((out / "record.json").read_text())["steps_done"] == 1
    from safetensors.torch import load_file
    weights = load_file(str(out / "best" / "adapter_model.safetensors"))
    assert weights and all(str(w.dtype) in ("torch.float32", "torch.float16") for w in weights.values())
    backend.clear_cache()
