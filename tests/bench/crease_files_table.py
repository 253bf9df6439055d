#!/usr/bin/env python3
"""results.jsonl (from crease_files.sh) -> markdown table + summary on stdout.
Usage: crease_files_table.py results.jsonl [fold_amount] [list.txt]
Fold criterion: fold exit 0, converged true, max_rel_edge_error <= 0.5 % and wall time <= 10 s."""
import json, re, sys, collections
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
amt = sys.argv[2] if len(sys.argv) > 2 else '0.5'
MAX_ERR_PCT, MAX_WALL = 0.5, 10.0
CODE = re.compile(r'(error|warning) \[([A-Za-z0-9_]+)\]')

def codes(text, kind):
    return [c for k, c in CODE.findall(text or '') if k == kind]

def fmt(x, f='{:.3g}'):
    if x is None: return '-'
    if isinstance(x, bool): return 'yes' if x else 'no'
    if isinstance(x, (int, float)): return f.format(x)
    return str(x)

out = []
out.append(f'# paperfold on Origami Simulator examples (fold amount {amt})\n')
out.append('max edge err = report max_rel_edge_error × 100; bending / crease rms in degrees (report units); '
           'time_ms = report time_ms (crease_solve_ms in brackets); wall = /usr/bin/time of the fold command. '
           'warnings = codes printed by convert and fold (`warning [code]`), plus report warnings texts without a code.\n')
out.append('| # | example | converts | folds (exit) | max edge err % | converged | facet_bending_max | crease_angle_rms_error | prescribed creases | time_ms (crease) | wall s | warnings |')
out.append('|---|---|---|---|---|---|---|---|---|---|---|---|')
refusals = collections.defaultdict(list)
passing, failing, conv_ok = [], [], []
for i, r in enumerate(rows, 1):
    name = r['name']
    cerr = codes(r.get('convert_msg'), 'error')
    cwarn = codes(r.get('convert_msg'), 'warning')
    if r['convert_rc'] == 0:
        conv = 'y'
        conv_ok.append(name)
    else:
        code = cerr[0] if cerr else ('timeout' if r['convert_rc'] == 124 else f'exit {r["convert_rc"]}')
        conv = f'n [{code}]'
        refusals[code].append(name)
    rep = r.get('report') or {}
    fwarn = codes(r.get('fold_msg'), 'warning') + [f'fold-error:{c}' for c in codes(r.get('fold_msg'), 'error')]
    logged = ' '.join([r.get('fold_msg') or ''])
    extra = [w[:60] for w in rep.get('warnings', []) if w[:40] not in logged]
    warns = list(dict.fromkeys(cwarn + fwarn)) + (['report: ' + '; '.join(extra)] if extra else [])
    err = rep.get('max_rel_edge_error')
    errpct = None if err is None else 100.0 * err
    if 'fold_rc' in r:
        frc = r['fold_rc']
        folds = str(frc) + (' (timeout)' if frc == 124 else '')
        reasons = []
        if frc != 0: reasons.append('fold exit %d%s' % (frc, ' (timeout 60 s)' if frc == 124 else '') + (': ' + ','.join(codes(r.get('fold_msg'), 'error')) if codes(r.get('fold_msg'), 'error') else ''))
        else:
            if errpct is None: reasons.append('no report')
            elif errpct > MAX_ERR_PCT: reasons.append(f'error {errpct:.3g} %')
            if rep.get('converged') is False: reasons.append('not converged')
            if r.get('wall_s') is not None and r['wall_s'] > MAX_WALL: reasons.append(f'time {r["wall_s"]:.1f} s')
        (failing if reasons else passing).append((name, reasons))
    else:
        folds = '-'
    t = rep.get('time_ms'); cs = rep.get('crease_solve_ms')
    tcol = '-' if t is None else (f'{t:.1f}' + ('' if cs is None else f' ({cs:.1f})'))
    out.append(f'| {i} | {name} | {conv} | {folds} | {fmt(errpct)} | {fmt(rep.get("converged"))} | '
               f'{fmt(rep.get("facet_bending_max"))} | {fmt(rep.get("crease_angle_rms_error"))} | '
               f'{fmt(rep.get("prescribed_creases"), "{}")} | {tcol} | {fmt(r.get("wall_s"), "{:.2f}")} | {", ".join(warns) or "-"} |')
N = len(rows)
out.append('\n## Summary\n')
out.append(f'- examples measured: {N}')
out.append(f'- convert: {len(conv_ok)} of {N} convert; {N - len(conv_ok)} are refused')
out.append(f'- fold at {amt}: of the {len(conv_ok)} that convert, **{len(passing)}** fold with exit 0, converged, max edge error ≤ {MAX_ERR_PCT} % and wall ≤ {MAX_WALL:.0f} s; {len(failing)} do not')
loose = [n for n, rs in failing if rs == ['not converged']]
out.append(f'  (without the converged requirement: {len(passing) + len(loose)})')
out.append('\n### Refusal codes (convert)\n')
for code, names in sorted(refusals.items(), key=lambda kv: (-len(kv[1]), kv[0])):
    out.append(f'- `{code}` ({len(names)}): ' + ', '.join(names))
if not refusals: out.append('- none')
out.append('\n### Failing the fold criterion\n')
for name, reasons in failing:
    out.append(f'- {name}: ' + '; '.join(reasons))
if not failing: out.append('- none')
print('\n'.join(out))
