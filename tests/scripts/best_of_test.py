#!/usr/bin/env python3
"""scripts/loss_diagnostics.py best-of on three hand-made rows: the drives every row holds, the
share at least one row completes (with and without the oracle), how the drives no row completes
end for the oracle, and --against. Stdlib only; exits 1 on a mismatch."""
import json, os, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, '..', '..', 'scripts', 'loss_diagnostics.py')


def episode(predictor, ep, outcome, oracle=False):
    e = {'scenario': 'hall', 'episode': ep, 'motion': 'replay', 'controller': 'planner',
         'predictor': predictor, 'risk_model': 'chance', 'risk_budget': 0.05, 'oracle': oracle,
         'success': outcome == 'success', 'collision': outcome in ('unseen', 'avoidable'),
         'collision_unobserved': outcome == 'unseen', 'collision_robot_stopped': False,
         'status': 'timeout' if outcome == 'timeout' else 'x'}
    return json.dumps(e)


def main():
    # Four drives (0..3) in every row; row b also has drive 4, which is not common.
    rows = {'a': ('cv', False, ['success', 'timeout', 'avoidable', 'unseen']),
            'b': ('sfm', False, ['timeout', 'timeout', 'success', 'unseen', 'success']),
            'o': ('oracle', True, ['success', 'success', 'success', 'unseen'])}
    with tempfile.TemporaryDirectory() as tmp:
        folders = []
        for name, (pred, oracle, outs) in rows.items():
            d = os.path.join(tmp, name)
            os.makedirs(d)
            with open(os.path.join(d, 'episodes_0of1.jsonl'), 'w') as f:
                for ep, o in enumerate(outs):
                    f.write(episode(pred, ep, o, oracle) + '\n')
            folders.append(d)
        out = subprocess.run([sys.executable, SCRIPT, 'best-of', *folders, '--against', 'cv'],
                             capture_output=True, text=True)
        text = out.stdout + out.stderr
        want = ['4 drives held by all 3 rows',
                'at least one row completes: 3 (75.0 %); at least one row without the oracle: 2 (50.0 %)',
                'the 1 drives no row completes, as planner oracle chance 0.05 replay ends them: 1 unseen',
                'planner cv chance 0.05 replay: fails 2 drives another row completes: 1 timeout, 1 avoidable']
        missing = [w for w in want if w not in text]
        if out.returncode != 0 or missing:
            print('best-of: exit', out.returncode, 'missing', missing, '\n' + text)
            return 1
        bad = subprocess.run([sys.executable, SCRIPT, 'best-of', os.path.join(tmp, 'nowhere')],
                             capture_output=True, text=True)
        if bad.returncode == 0 or 'not a folder' not in bad.stdout + bad.stderr:
            print('best-of accepted a missing folder:', bad.stdout + bad.stderr)
            return 1
    print('best-of: 2 checks passed')
    return 0


if __name__ == '__main__':
    sys.exit(main())
