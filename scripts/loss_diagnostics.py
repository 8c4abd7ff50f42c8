#!/usr/bin/env python3
"""What surrounds the closed loop's losses, from committed episode files and the recordings.

  scripts/loss_diagnostics.py infeasible DIR [--data PATH]
      for every `infeasible` cycle: the nearest recorded pedestrian's distance from the robot
      at the cycle's time (0.2 m bins), the robot's speed, the previous cycle's status
  scripts/loss_diagnostics.py avoidable DIR
      for every avoidable collision (seen in time, robot moving): the cycles of the 2.5 s before
      it (time to contact, status, plan risk, executed bound)
  scripts/loss_diagnostics.py appearances DIR [--data PATH]
      where the pedestrians met too late appeared: the earlier appearances per second within 1 m
      of their first positions, against a random point of each drive (the recordings before each
      episode's start only), and how many of those contacts came within 2 s of the start
  scripts/loss_diagnostics.py occupied-goal DIR [--data PATH]
      per outcome, the drives whose goal a recorded pedestrian (not the replaced one) held within
      0.6 m (contact distance) for at least half of the last 4 s of the time limit, and within
      0.3 m (inside the goal disc: no arrival without contact); the goals come from the episode
      set files under scenarios/data/closed_loop
  scripts/loss_diagnostics.py fresh DIR [--data PATH] [--predictor NAME] [--budget D]
      how often a cycle has a pedestrian first recorded in the last 1.2 s (three cycles) within
      2 m of the robot (a fresh appearance within reach): over all cycles, over the infeasible
      ones, and over the cycles of the 2 s before each avoidable collision; the replaced
      pedestrian is left out
  scripts/loss_diagnostics.py human-walk DIR [--data PATH]
      replace-protocol drives only: whether the replaced pedestrian's own recorded walk came
      within contact distance (0.6 m, the loop's robot + pedestrian radii, in continuous time
      between samples) of another recorded pedestrian, and how soon after its start; per row,
      the robot's outcomes on the drives whose walk had such a contact and on the others, and
      how many of its collisions were with someone the walk itself came that close to; and the
      same split by whether the pedestrian walked faster than the robot's 1.2 m/s on average
  scripts/loss_diagnostics.py unseen DIR [--data PATH]
      per row, the collisions with pedestrians seen too late by how long before the contact the
      pedestrian's recording began (under 0.5 s, 0.5 to 1 s, 1 s and more, or before the drive)
      and how far from the robot its first sample was (within contact: it appeared inside the
      robot's contact disc), and for those met 0.5 s or more after it whether the tracks that
      began near the same place earlier (the recording's past) moved the way it did
  scripts/loss_diagnostics.py best-of DIR [DIR ...] [--motion M] [--against TEXT]
      on the drives that every row of the folders holds (a row: controller, predictor, risk model,
      budget or delta, motion), how many at least one row completes, with and without the oracle
      rows, each row's own success on them, and how the drives no row completes end for the
      oracle (or, without one, for the most successful row): the most any one of these
      controllers could reach, if it were as good as all of them together on every drive; with
      --against, for each row whose name holds TEXT, how it fails the drives another row completes
  scripts/loss_diagnostics.py latency DIR
      p50 / p95 / p99 of each cycle's prediction, planning and their sum, ms, as the cycle logs
      hold them (thread CPU when the files' planner line says cpu_time_budget: true, else wall)

DIR holds `covnav run` episode files (.jsonl or .jsonl.gz) of the ETH/UCY crossing or replace
sets. Stdlib only. --data defaults to $COVNAV_DATA or ../shared/data/eth_ucy.
"""
import bisect, collections, glob, gzip, json, math, os, re, sys

FILES = {'eth': 'eth/test/biwi_eth.txt', 'hotel': 'hotel/test/biwi_hotel.txt',
         'univ': 'univ/test/students003.txt', 'zara1': 'zara1/test/crowds_zara01.txt',
         'zara2': 'zara2/test/crowds_zara02.txt'}


def episodes(folder):
    for f in sorted(glob.glob(os.path.join(folder, '*.jsonl*'))):
        if f.endswith('.jsonl') and os.path.exists(f + '.gz'):
            continue  # the same episodes, committed gzipped beside the working file
        op = gzip.open if f.endswith('.gz') else open
        with op(f, 'rt') as h:
            for line in h:
                yield json.loads(line)


def tracks(data, scene, cache={}):
    if scene not in cache:
        step = 0.4 * 10 / 6 if scene == 'eth' else 0.4  # biwi_eth: 0.667 s per 10 frames
        by = collections.defaultdict(list)
        for line in open(os.path.join(data, FILES[scene])):
            f, i, x, y = line.split()[:4]
            by[int(float(i))].append((float(f) / 10 * step, float(x), float(y)))
        for k in by:
            by[k].sort()
        cache[scene] = by
    return cache[scene]


def position(track, t):
    ts = [p[0] for p in track]
    if t < ts[0] or t > ts[-1]:
        return None
    j = bisect.bisect_left(ts, t)
    if j == 0:
        return track[0][1:]
    a, b = track[j - 1], track[j]
    f = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 0.0
    return (a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]))


def infeasible(folder, data):
    bins, speeds, before, n = collections.Counter(), [], collections.Counter(), 0
    for e in episodes(folder):
        scene = e['scenario'].split('_')[0]
        rob = e.get('robot')
        if not rob:
            sys.exit('the episodes carry no robot rows')
        for k, c in enumerate(e['cycle_log']):
            if c['status'] != 'infeasible':
                continue
            t, x, y, _, v = min(rob, key=lambda r: abs(r[0] - c['t_s']))
            d = min((math.hypot(p[0] - x, p[1] - y) for i, tr in tracks(data, scene).items()
                     if i != e.get('replaces_agent', -1) for p in [position(tr, t)] if p),
                    default=float('inf'))
            n += 1
            bins[10 if d >= 2.0 else int(d / 0.2)] += 1
            speeds.append(v)
            before[e['cycle_log'][k - 1]['status'] if k > 0 else 'start'] += 1
    print('infeasible cycles', n)
    print('nearest pedestrian, 0.2 m bins (10: >= 2 m):', sorted(bins.items()))
    speeds.sort()
    if speeds:
        print('robot speed p25 / p50 / p75:', [speeds[int(q * len(speeds))] for q in (0.25, 0.5, 0.75)])
    print('previous cycle:', dict(before))


def avoidable(folder):
    for e in episodes(folder):
        if not e['collision'] or e['collision_unobserved'] or e['collision_robot_stopped']:
            continue
        tc = e['collision_time_s']
        seq = [(round(c['t_s'] - tc, 1), c['status'], round(c['plan_risk'], 2), round(c['risk_bound'], 3))
               for c in e['cycle_log'] if tc - 2.5 <= c['t_s'] <= tc]
        print(e['scenario'], e['episode'], 'agent', e['collision_agent'], seq)


def rate_before(data, scene, t, x, y, radius=1.0):
    tr = tracks(data, scene)
    first = min(v[0][0] for v in tr.values())
    n = sum(1 for v in tr.values() if v[0][0] < t and math.hypot(v[0][1] - x, v[0][2] - y) <= radius)
    return n / max(1e-9, t - first)


def appearances(folder, data):
    import random, statistics
    rng = random.Random(1)
    unseen, drives, early = [], [], 0
    for e in episodes(folder):
        scene = e['scenario'].split('_')[0]
        t0 = e['start_time_s']
        if e['collision'] and e['collision_unobserved']:
            _, bx, by = tracks(data, scene)[e['collision_agent']][0]
            unseen.append(rate_before(data, scene, t0, bx, by))
            early += e['collision_time_s'] - t0 <= 2.0
        if e.get('robot'):
            r = rng.choice(e['robot'])
            drives.append(rate_before(data, scene, t0, r[1], r[2]))
    if unseen:
        print('unseen contacts', len(unseen), 'median rate at their first positions %.4f /s' % statistics.median(unseen),
              '; within 2 s of the start:', early)
    if drives:
        print('random drive points', len(drives), 'median rate %.4f /s' % statistics.median(drives))


def fresh_within_reach(data, scene, t, x, y, skip, window=1.2, reach=2.0, cache={}):
    """Whether a pedestrian first recorded in (t - window, t] is within reach of (x, y) at t."""
    if scene not in cache:
        tr = tracks(data, scene)
        cache[scene] = sorted((v[0][0], i) for i, v in tr.items())
    firsts = cache[scene]
    lo = bisect.bisect_right(firsts, (t - window, float('inf')))
    hi = bisect.bisect_right(firsts, (t, float('inf')))
    for _, i in firsts[lo:hi]:
        if i == skip:
            continue
        p = position(tracks(data, scene)[i], t)
        if p and math.hypot(p[0] - x, p[1] - y) <= reach:
            return True
    return False


def fresh(folder, data, predictor=None, budget=None):
    counts = collections.Counter()
    for e in episodes(folder):
        if predictor and e['predictor'] != predictor:
            continue
        if budget is not None and e.get('risk_budget') != budget:
            continue
        scene = e['scenario'].split('_')[0]
        rob = e.get('robot')
        if not rob:
            sys.exit('the episodes carry no robot rows')
        ts = [r[0] for r in rob]
        skip = e.get('replaces_agent', -1)
        tc = e['collision_time_s'] if (e['collision'] and not e['collision_unobserved'] and
                                      not e['collision_robot_stopped']) else None
        for c in e['cycle_log']:
            j = min(len(rob) - 1, bisect.bisect_left(ts, c['t_s']))
            _, x, y, _, _ = rob[j]
            f = fresh_within_reach(data, scene, c['t_s'], x, y, skip)
            counts['cycles'] += 1
            counts['cycles fresh'] += f
            if c['status'] == 'infeasible':
                counts['infeasible'] += 1
                counts['infeasible fresh'] += f
            if tc is not None and tc - 2.0 <= c['t_s'] <= tc:
                counts['before avoidable'] += 1
                counts['before avoidable fresh'] += f
        counts['avoidable collisions'] += tc is not None
    for k in ('cycles', 'infeasible', 'before avoidable'):
        n = counts[k]
        print('%-18s %6d, with a fresh appearance within 2 m: %5.1f %%' %
              (k, n, 100.0 * counts[k + ' fresh'] / n if n else float('nan')))
    print('avoidable collisions', counts['avoidable collisions'])


def set_episodes(scenario):
    """The episodes (goal, replaced agent) of a shipped episode set, by the scenario's name."""
    here = os.path.join(os.path.dirname(__file__), '..', 'scenarios', 'data', 'closed_loop')
    scene, _, rest = scenario.partition('_')
    dev = rest.endswith('_dev')
    kind = rest[:-4] if dev else rest
    name = scene + ('_replace' if kind == 'replace' else '') + ('_dev' if dev else '')
    path = os.path.join(here, 'dev' if dev else '', name + '.yaml')
    out = []
    pat = re.compile(r'\s+- \{start: \[[-\d.]+, [-\d.]+\], goal: \[([-\d.]+), ([-\d.]+)\]'
                     r'.*?(?:replaces: (\d+))?\}')
    for line in open(path):
        m = pat.match(line)
        if m:
            out.append(((float(m.group(1)), float(m.group(2))),
                        int(m.group(3)) if m.group(3) else None))
    return out


def occupied_goal(folder, data, tail_s=4.0):
    sets, total, held, inside = {}, collections.Counter(), collections.Counter(), collections.Counter()
    for e in episodes(folder):
        name = e['scenario']
        if name not in sets:
            sets[name] = set_episodes(name)
        (gx, gy), replaced = sets[name][e['episode']]
        tr = tracks(data, name.split('_')[0])
        t1 = e['start_time_s'] + e['time_limit_s']
        near = {0.6: 0, 0.3: 0}
        steps = int(tail_s / 0.4) + 1
        for j in range(steps):
            t = t1 - tail_s + 0.4 * j
            d = min((math.hypot(p[0] - gx, p[1] - gy) for i, trk in tr.items() if i != replaced
                     for p in [position(trk, t)] if p), default=1e9)
            for r in near:
                near[r] += d < r
        total[e['status']] += 1
        held[e['status']] += near[0.6] >= 0.5 * steps
        inside[e['status']] += near[0.3] >= 0.5 * steps
    print('outcome | drives | goal held within 0.6 m | within 0.3 m (half the last %g s)' % tail_s)
    for st in sorted(total):
        print('%s | %d | %d | %d' % (st, total[st], held[st], inside[st]))


def closest_on_piece(ax, ay, bx, by):
    """Least |a + s (b - a)| over s in [0, 1]: the relative position linear between two instants."""
    dx, dy = bx - ax, by - ay
    dd = dx * dx + dy * dy
    s = 0.0 if dd == 0 else max(0.0, min(1.0, -(ax * dx + ay * dy) / dd))
    return math.hypot(ax + s * dx, ay + s * dy), s


def walk_contact(tr, replaced, contact=0.6):
    """(the first time after the replaced pedestrian's first sample at which another recorded
    pedestrian came within `contact` of it, both linear between samples, or None; the ids of
    those who did)."""
    own = tr[replaced]
    t0, t1 = own[0][0], own[-1][0]
    first, partners = None, set()
    for i, other in tr.items():
        if i == replaced or other[-1][0] < t0 or other[0][0] > t1:
            continue
        lo, hi = max(t0, other[0][0]), min(t1, other[-1][0])
        ts = sorted({p[0] for p in own + other if lo <= p[0] <= hi} | {lo, hi})
        for a, b in zip(ts, ts[1:]):
            pa, qa, pb, qb = position(own, a), position(other, a), position(own, b), position(other, b)
            d, s = closest_on_piece(pa[0] - qa[0], pa[1] - qa[1], pb[0] - qb[0], pb[1] - qb[1])
            if d < contact:
                t = a + s * (b - a)
                first = t if first is None else min(first, t)
                partners.add(i)
                break
    return (None if first is None else first - t0), partners


def outcome(e):
    if e['success']:
        return 'success'
    if e['collision']:
        if e['collision_unobserved']:
            return 'unseen'
        return 'walk-in' if e['collision_robot_stopped'] else 'avoidable'
    return e['status']


ROBOT_MAX_SPEED = 1.2  # the closed loop's unicycle (planner::RobotOptions)


def walk_speed(track):
    """Mean speed over a recorded track: its path length over its duration."""
    length = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(track, track[1:]))
    return length / max(1e-9, track[-1][0] - track[0][0])


def human_walk(folder, data):
    walks, rows = {}, collections.defaultdict(lambda: collections.defaultdict(collections.Counter))
    with_partner = collections.Counter()
    for e in episodes(folder):
        if e.get('replaces_agent', -1) < 0:
            continue
        scene = e['scenario'].split('_')[0]
        key = (scene, e['replaces_agent'])
        if key not in walks:
            walks[key] = walk_contact(tracks(data, scene), e['replaces_agent'])
        row = '%s %s' % (e['predictor'], e.get('risk_budget') or e.get('delta'))
        first, partners = walks[key]
        part = 'contact' if first is not None else 'clear'
        rows[row][part][outcome(e)] += 1
        own = tracks(data, scene)[e['replaces_agent']]
        fast = walk_speed(own) > ROBOT_MAX_SPEED
        rows[row]['faster than the robot' if fast else 'at most its speed'][outcome(e)] += 1
        if e['collision'] and not e['static_collision']:
            with_partner[(row, part)] += e['collision_agent'] in partners
    per_scene = collections.defaultdict(collections.Counter)
    for (scene, _), (t, _p) in sorted(walks.items()):
        c = per_scene[scene]
        c['walks'] += 1
        c['contact'] += t is not None
        c['within 2 s'] += t is not None and t <= 2.0
        c['fast'] += walk_speed(tracks(data, scene)[_]) > ROBOT_MAX_SPEED
    print('scene | walks | own walk within 0.6 m of another pedestrian | of them within 2 s of its start'
          ' | walked faster than the robot can (mean over the walk > %.1f m/s)' % ROBOT_MAX_SPEED)
    for scene, c in sorted(per_scene.items()) + [('all', sum(per_scene.values(), collections.Counter()))]:
        print('%s | %d | %d (%.1f %%) | %d | %d' % (scene, c['walks'], c['contact'],
                                                   100.0 * c['contact'] / max(1, c['walks']),
                                                   c['within 2 s'], c['fast']))
    names = ['success', 'unseen', 'walk-in', 'avoidable', 'timeout']
    print('row | the walk | drives | ' + ' | '.join(names) + ' | other | collisions with a walk partner')
    for row in sorted(rows):
        for part in ('contact', 'clear', 'faster than the robot', 'at most its speed'):
            c = rows[row][part]
            n = sum(c.values())
            if n:
                print('%s | %s | %d | %s | %d | %s' % (row, part, n, ' | '.join(
                    '%d (%.1f %%)' % (c[k], 100.0 * c[k] / n) for k in names),
                    n - sum(c[k] for k in names),
                    with_partner[(row, part)] if part in ('contact', 'clear') else '-'))


def robot_at(e, t):
    """The robot's (x, y) at time t, linear between the episode's robot rows."""
    rows = e['robot']
    for a, b in zip(rows, rows[1:]):
        if a[0] <= t <= b[0]:
            f = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 0.0
            return (a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]))
    return tuple(rows[-1][1:3]) if t > rows[-1][0] else tuple(rows[0][1:3])


def first_velocity(track):
    (t0, x0, y0), (t1, x1, y1) = track[0], track[1]
    return ((x1 - x0) / (t1 - t0), (y1 - y0) / (t1 - t0))


def entry_prior(tr, agent, radius=1.5, least=3):
    """The angle (degrees) between the agent's first velocity and the mean first velocity of the
    tracks that began within `radius` of its first position before it did (the recording's
    past), or None with fewer than `least` such tracks or a track of one sample."""
    a = tr[agent]
    if len(a) < 2:
        return None
    t0, x0, y0 = a[0]
    near = [first_velocity(o) for i, o in tr.items() if i != agent and len(o) > 1 and
            o[0][0] < t0 and math.hypot(o[0][1] - x0, o[0][2] - y0) < radius]
    if len(near) < least:
        return None
    mx, my = sum(v[0] for v in near) / len(near), sum(v[1] for v in near) / len(near)
    vx, vy = first_velocity(a)
    d = abs(math.degrees(math.atan2(vy, vx) - math.atan2(my, mx))) % 360.0
    return min(d, 360.0 - d)


def unseen(folder, data):
    bins = ['before the drive', 'under 0.5 s', '0.5 to 1 s', '1 s and more']
    rows = collections.defaultdict(collections.Counter)
    near = collections.defaultdict(list)
    for e in episodes(folder):
        if not (e['collision'] and e['collision_unobserved']) or e['collision_agent'] < 0:
            continue
        row = '%s %s' % (e['predictor'], e.get('risk_budget') or e.get('delta'))
        first = tracks(data, e['scenario'].split('_')[0])[e['collision_agent']][0]
        if first[0] < e['start_time_s']:
            rows[row][bins[0]] += 1
            continue
        lag = e['collision_time_s'] - first[0]
        rows[row][bins[1] if lag < 0.5 else bins[2] if lag < 1.0 else bins[3]] += 1
        rx, ry = robot_at(e, first[0])
        near[row].append(math.hypot(first[1] - rx, first[2] - ry))
        rows[row]['inside'] += near[row][-1] <= 0.6
        if lag >= 0.5:
            prior = entry_prior(tracks(data, e['scenario'].split('_')[0]), e['collision_agent'])
            if prior is not None:
                rows[row]['with a prior'] += 1
                rows[row]['prior within 30 deg'] += prior <= 30.0
    print('row | unseen collisions | recording began ' + ' | '.join(bins) +
          ' | first sample from the robot, median m | first sample within contact (0.6 m)' +
          ' | 0.5 s and more: with 3+ earlier tracks begun within 1.5 m, their mean first' +
          ' velocity within 30 degrees')
    for row in sorted(rows):
        c, d = rows[row], sorted(near[row])
        print('%s | %d | %s | %s | %d | %d, %d' % (
            row, sum(c[b] for b in bins), ' | '.join(str(c[b]) for b in bins),
            '%.2f' % d[len(d) // 2] if d else '-', c['inside'], c['with a prior'],
            c['prior within 30 deg']))


def row_name(e):
    budget = e.get('risk_budget') or e.get('delta')
    return ' '.join(str(x) for x in (e.get('controller', 'planner'), e['predictor'],
                                     e.get('risk_model', ''), budget if budget is not None else '-',
                                     e.get('motion', 'replay')))


def best_of(folders, motion=None, against=None):
    drives = collections.defaultdict(dict)
    for folder in folders:
        for e in episodes(folder):
            if motion is not None and e.get('motion', 'replay') != motion:
                continue
            drives[(e['scenario'], e['episode'], e.get('motion', 'replay'))][row_name(e)] = e
    rows = sorted({r for d in drives.values() for r in d})
    common = [k for k, d in drives.items() if len(d) == len(rows)]
    if not common:
        sys.exit('loss_diagnostics: no drive is held by every row (mixed motions? try --motion)')
    n = len(common)
    print(f'{n} drives held by all {len(rows)} rows')
    per = {r: sum(drives[k][r]['success'] for k in common) for r in rows}
    for r in sorted(rows, key=lambda r: -per[r]):
        print('  %-70s %5.1f %%' % (r, 100.0 * per[r] / n))
    some = [k for k in common if any(e['success'] for e in drives[k].values())]
    no_oracle = [k for k in common if any(e['success'] for e in drives[k].values() if not e.get('oracle'))]
    print('at least one row completes: %d (%.1f %%); at least one row without the oracle: %d (%.1f %%)'
          % (len(some), 100.0 * len(some) / n, len(no_oracle), 100.0 * len(no_oracle) / n))
    oracle = [r for r in rows if drives[common[0]][r].get('oracle')]
    ref = oracle[0] if oracle else max(rows, key=lambda r: per[r])
    lost = collections.Counter(outcome(drives[k][ref]) for k in common if k not in some)
    print(f'the {n - len(some)} drives no row completes, as {ref} ends them: ' +
          ', '.join(f'{v} {k}' for k, v in lost.most_common()))
    for r in rows:
        if against is None or against not in r:
            continue
        missed = [k for k in some if not drives[k][r]['success']]
        how = collections.Counter(outcome(drives[k][r]) for k in missed)
        print(f'{r}: fails {len(missed)} drives another row completes: ' +
              ', '.join(f'{v} {k}' for k, v in how.most_common()))


def latency(folder):
    rows = {'prediction': [], 'planning': [], 'cycle': []}
    for e in episodes(folder):
        for c in e['cycle_log']:
            rows['prediction'].append(c['prediction_ms'])
            rows['planning'].append(c['planning_ms'])
            rows['cycle'].append(c['prediction_ms'] + c['planning_ms'])
    for name, xs in rows.items():
        xs.sort()
        if xs:
            q = [xs[min(len(xs) - 1, int(f * len(xs)))] for f in (0.5, 0.95, 0.99)]
            print('%-10s %d cycles: p50 %.1f  p95 %.1f  p99 %.1f ms' % (name, len(xs), *q))


def pop_flags(args, names):
    """Removes each `--flag VALUE` of names from args; returns {flag: value}."""
    out = {}
    for flag in names:
        if flag in args:
            k = args.index(flag)
            if k + 1 >= len(args):
                sys.exit(f'loss_diagnostics: {flag} needs a value')
            out[flag] = args[k + 1]
            del args[k:k + 2]
    return out


if __name__ == '__main__':
    args = sys.argv[1:]
    data = os.environ.get('COVNAV_DATA', os.path.join(os.path.dirname(__file__), '..', '..', 'shared', 'data', 'eth_ucy'))
    if '--data' in args:
        k = args.index('--data')
        data = args[k + 1]
        del args[k:k + 2]
    opts = pop_flags(args, ('--predictor', '--budget'))
    if '--budget' in opts:
        try:
            budget = float(opts['--budget'])
        except ValueError:
            budget = float('nan')
        if not 0.0 < budget < 1.0:
            sys.exit(f"loss_diagnostics: --budget must be a number in (0, 1), got '{opts['--budget']}'")
    if args and args[0] == 'best-of':
        flags = pop_flags(args, ('--motion', '--against'))
        if len(args) < 2:
            sys.exit(__doc__)
        for folder in args[1:]:
            if not os.path.isdir(folder):
                sys.exit(f"loss_diagnostics: '{folder}' is not a folder of episode files")
        best_of(args[1:], flags.get('--motion'), flags.get('--against'))
        sys.exit(0)
    if len(args) != 2 or args[0] not in ('infeasible', 'avoidable', 'appearances', 'latency', 'occupied-goal',
                                         'fresh', 'human-walk', 'unseen'):
        sys.exit(__doc__)
    if not os.path.isdir(args[1]):
        sys.exit(f"loss_diagnostics: '{args[1]}' is not a folder of episode files")
    if args[0] == 'fresh':
        fresh(args[1], data, opts.get('--predictor'),
              float(opts['--budget']) if '--budget' in opts else None)
    elif args[0] == 'infeasible':
        infeasible(args[1], data)
    elif args[0] == 'avoidable':
        avoidable(args[1])
    elif args[0] == 'latency':
        latency(args[1])
    elif args[0] == 'unseen':
        unseen(args[1], data)
    elif args[0] == 'human-walk':
        human_walk(args[1], data)
    elif args[0] == 'occupied-goal':
        occupied_goal(args[1], data)
    else:
        appearances(args[1], data)
