"""Exact LoRA soup: delta = a*B1A1 + (1-a)*B2A2 as one adapter of rank r1+r2 (A stacked, B concatenated)."""
import json, sys, shutil, math, pathlib, torch
from safetensors.torch import load_file, save_file
p1, p2, a, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), float(sys.argv[3]), pathlib.Path(sys.argv[4])
c1 = json.loads((p1/'adapter_config.json').read_text()); c2 = json.loads((p2/'adapter_config.json').read_text())
s1 = c1['lora_alpha']/c1['r']; s2 = c2['lora_alpha']/c2['r']
w1 = load_file(str(p1/'adapter_model.safetensors')); w2 = load_file(str(p2/'adapter_model.safetensors'))
r = c1['r'] + c2['r']; scale = 2.0  # new scaling lora_alpha/r
o = {}
for k in w1:
    if 'lora_A' not in k: continue
    kb = k.replace('lora_A', 'lora_B')
    A1, B1, A2, B2 = (t.float() for t in (w1[k], w1[kb], w2[k], w2[kb]))
    f1 = math.sqrt(a*s1/scale); f2 = math.sqrt((1-a)*s2/scale)
    o[k] = torch.cat([f1*A1, f2*A2], 0).to(torch.float16).contiguous()
    o[kb] = torch.cat([f1*B1, f2*B2], 1).to(torch.float16).contiguous()
out.mkdir(parents=True, exist_ok=True)
save_file(o, str(out/'adapter_model.safetensors'))
c = dict(c1); c['r'] = r; c['lora_alpha'] = int(scale*r)
(out/'adapter_config.json').write_text(json.dumps(c, indent=2))
print('ok', out, r)
