"""The feasibility oracle for a batch's worlds (damn_sim's `feasible`, damn_sim README): per
world whether the vehicle can reach its goal at all, and the length of the shortest way, so
that a table can count success over the feasible worlds and compare each time to goal with
the oracle's path at cruise speed. Runs on the submitting machine, once per world and oracle
option set; the answers are kept in the batch folder's oracle.yaml (a batch run again, or
--summarize, reads them)."""
import hashlib
import os
import statistics
import subprocess

import yaml
from catkin.find_in_workspaces import find_in_workspaces

CACHE = 'oracle.yaml'


def add_arguments(ap):
    """--no-oracle, --oracle-arg and --cruise-speed on a batch tool's parser."""
    ap.add_argument('--no-oracle', action='store_true', help="do not run damn_sim's feasibility oracle on the worlds")
    ap.add_argument('--oracle-arg', action='append', default=[], metavar='ARG',
                    help="one more option for damn_sim's feasible (repeatable), e.g. --oracle-arg=--no-reverse")
    ap.add_argument('--cruise-speed', type=float, default=3.0,
                    help="m/s: the oracle's time is its path length over this (default 3, config/demo.yaml's)")


def binary():
    found = find_in_workspaces(search_dirs=['libexec'], project='damn_sim', path='feasible', first_match_only=True)
    if not found:
        raise RuntimeError("damn_sim's feasible is not built (catkin_make in the workspace)")
    return found[0]


def _key(world, args):
    with open(world, 'rb') as f:
        h = hashlib.sha256(f.read())
    h.update(repr(list(args)).encode())
    return h.hexdigest()[:16]


def check(world, args=()):
    """The oracle's answer for one world file: verdict, feasible, path_length, reverse_length,
    reversals, straight_line, expansions, seconds; verdict 'error' (feasible None) when the
    tool failed, with its message."""
    try:
        proc = subprocess.run([binary(), world] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              universal_newlines=True)
    except (RuntimeError, OSError) as e:  # not built: the batch runs on without answers
        return {'verdict': 'error', 'feasible': None, 'error': str(e)}
    if proc.returncode not in (0, 1, 3):
        return {'verdict': 'error', 'feasible': None, 'error': proc.stderr.strip().splitlines()[-1:]}
    r = yaml.safe_load(proc.stdout)
    r.pop('world', None)
    return r


def check_all(worlds, out, args=()):
    """{world path: answer} for every world, from out/oracle.yaml where it is there already
    (same world content and args), else by running the tool; the cache is written back."""
    path = os.path.join(out, CACHE)
    cache = {}
    if os.path.exists(path):
        with open(path) as f:
            cache = yaml.safe_load(f) or {}
    answers = {}
    for w in worlds:
        k = _key(w, args)
        if k not in cache:
            cache[k] = dict(check(w, args), world=os.path.basename(w), args=list(args))
        answers[os.path.abspath(w)] = cache[k]
    with open(path, 'w') as f:
        yaml.safe_dump(cache, f, sort_keys=True)
    return answers


def distinct(answers):
    """The answers of check_all once per world content (the modes' copies of a generated world
    share one answer)."""
    return list({id(a): a for a in answers.values()}.values())


def read(folders, args=()):
    """{world file name: answer} from the oracle.yaml of result folders (for --summarize), the
    answers given with these oracle options."""
    found = {}
    for d in folders:
        p = os.path.join(d, CACHE)
        if os.path.exists(p):
            with open(p) as f:
                for a in (yaml.safe_load(f) or {}).values():
                    if list(a.get('args', [])) == list(args):
                        found[a['world']] = a
    return found


def annotate(rows, answers, cruise_speed):
    """Adds to each row its world's 'feasible', 'oracle_path_m' and, when it reached the goal,
    'time_vs_oracle' (time to goal / (oracle path / cruise_speed)). answers: by path or name."""
    for r in rows:
        w = str(r.get('world'))
        a = answers.get(os.path.abspath(w)) or answers.get(os.path.basename(w))
        if not a:
            continue
        r['feasible'] = a.get('feasible')
        r['oracle_path_m'] = a.get('path_length') if a.get('feasible') else None
        t = r.get('time_to_goal')
        if r.get('reached_goal') and t is not None and r['oracle_path_m']:
            r['time_vs_oracle'] = t / (r['oracle_path_m'] / cruise_speed)
    return rows


def summary(rows):
    """(feasible worlds, worlds with an answer, successes over the feasible ones (goal, 0
    collisions), median time_vs_oracle over those successes or None)."""
    known = [r for r in rows if r.get('feasible') is not None]
    feasible = [r for r in known if r['feasible']]
    ok = [r for r in feasible if r.get('reached_goal') and not r.get('collisions')]
    ratios = [r['time_vs_oracle'] for r in ok if r.get('time_vs_oracle') is not None]
    return len(feasible), len(known), len(ok), statistics.median(ratios) if ratios else None


def summary_line(rows):
    feasible, known, ok, ratio = summary(rows)
    if not known:
        return 'oracle: no answers'
    return 'oracle: %d of %d worlds feasible; success over the feasible %s; median time to goal / oracle time %s' % (
        feasible, known, '%.0f%% (%d/%d)' % (100.0 * ok / feasible, ok, feasible) if feasible else '-',
        '%.2fx' % ratio if ratio is not None else '-')
