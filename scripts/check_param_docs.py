#!/usr/bin/env python3
"""Checks that every nodelet's parameter table in its package README matches what it reads.

For every nodelet in every src/*/nodelet_plugins.xml: starts it standalone (`rosrun nodelet
nodelet standalone`) under one roscore of its own (a free port), with the minimum parameters
it needs (REQUIRED below), captures the start-up line `<private ns> reads: a b c` that
damn_common's rejectUnreadParams logs at DEBUG on `ros.damn_common.params`, stops it, and
compares the names read with the `~name` tokens of the nodelet's section in
src/<pkg>/README.md: the section whose heading names it in backticks (`pkg/Type`), up to the
next heading of the same or a higher level; in its prose every token, in a parameter table
(first column headed parameter or param) the tokens of the first column, other tables
(topics) left out. A token that is a placeholder alone (`~<name>: <reason>`) documents
nothing. In a token, `<...>` is one path element (`~behaviors/<name>/weight`),
`{a,b}` alternatives (`~turn/{min,max}`), a trailing `/...` any name below (`~back_up/...`).
damn_behaviors' "Common parameters" section applies to every nodelet of damn_behaviors and
damn_planners: a name read that matches it is documented; an entry of it that no nodelet
reads is stale.

Reports per nodelet: documented but not read (stale docs), read but not documented (missing
docs). Exits non-zero if any nodelet fails either way or does not start. With --junit FILE
it also writes a JUnit result (one test case per nodelet), like check_deps.py.
"""
import argparse
import glob
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from xml.sax.saxutils import escape

# Parameters without which a nodelet refuses to start, {param: value} under its private ns.
REQUIRED = {
    'damn_arbiter/Arbiter': {'behaviors': {'a': {'weight': 1.0}}},
    'damn_arbiter/FieldOfRegardArbiter': {'behaviors': {'a': {'weight': 1.0}}},
}
# Further start-ups whose reads are added, for parameters read only in some configurations.
VARIANTS = {
    'damn_behaviors/ObstacleAvoidance': [{'geofence': True}],  # ~polygon, ~spacing, ~map_frame
    # a coupled arbiter: ~<axis>/min, ...
    'damn_arbiter/Arbiter': [{'axes': ['turn', 'speed'], 'space': 'drive', 'behaviors': {'a': {'weight': 1.0}}}],
}
COMMON_SECTION = 'Common parameters'
COMMON_APPLIES_TO = ('damn_behaviors', 'damn_planners')
PARALLEL = 4          # nodelets started at a time
START_TIMEOUT = 20.0  # s for one nodelet to log its reads: line
PARAM_TABLE_HEADERS = ('parameter', 'parameters', 'param')


def nodelets(root):
    """[(package, 'pkg/Type')] of every nodelet_plugins.xml under src/."""
    found = []
    for path in sorted(glob.glob(os.path.join(root, 'src', '*', 'nodelet_plugins.xml'))):
        pkg = os.path.basename(os.path.dirname(path))
        for cls in ET.parse(path).getroot().iter('class'):
            found.append((pkg, cls.get('name')))
    return found


def sections(readme):
    """[(heading, level, [lines])] of a markdown file (fenced code left out)."""
    out, fenced = [], False
    for line in open(readme, encoding='utf-8'):
        if line.startswith('```'):
            fenced = not fenced
            continue
        if fenced:
            continue
        m = re.match(r'(#+)\s+(.*)', line)
        if m:
            out.append((m.group(2).strip(), len(m.group(1)), []))
        elif out:
            out[-1][2].append(line.rstrip('\n'))
    return out


def section_lines(secs, predicate):
    """The lines of the first section whose heading satisfies predicate, with its subsections."""
    for i, (heading, level, lines) in enumerate(secs):
        if predicate(heading):
            body = list(lines)
            for heading2, level2, lines2 in secs[i + 1:]:
                if level2 <= level:
                    break
                body += lines2
            return body
    return None


def doc_tokens(lines):
    """The `~name` tokens of the lines (parameter tables: of the first column; other tables: none)."""
    tokens, in_table, param_table = [], False, True
    for line in lines:
        text = line
        if line.lstrip().startswith('|'):
            cells = [c.strip() for c in re.split(r'(?<!\\)\|', line.strip().strip('|'))]
            if not in_table:
                in_table = True
                param_table = cells[0].strip('`').lower() in PARAM_TABLE_HEADERS
                continue
            if not param_table or set(cells[0]) <= set('-: '):
                continue
            text = cells[0]
        else:
            in_table = False
        for tok in re.findall(r'`~([\w/<>{},.]+)', text):
            tok = tok if tok.endswith('/...') else tok.rstrip('.,')
            if not re.fullmatch(r'<[^>]*>', tok) and tok not in tokens:
                tokens.append(tok)
    return tokens


def pattern(token):
    """A token → (regex, token): <x> one path element, {a,b} alternatives, /... anything below."""
    rx, i = '', 0
    while i < len(token):
        if token.startswith('/...', i) and i + 4 == len(token):
            rx += '/.+'
            i += 4
        elif token[i] == '<':
            j = token.index('>', i)
            rx += '[^/]+'
            i = j + 1
        elif token[i] == '{':
            j = token.index('}', i)
            rx += '(?:' + '|'.join(re.escape(a.strip()) for a in token[i + 1:j].split(',')) + ')'
            i = j + 1
        else:
            rx += re.escape(token[i])
            i += 1
    return re.compile(rx + '$'), token


def free_port():
    s = socket.socket()
    s.bind(('localhost', 0))
    port = s.getsockname()[1]
    s.close()
    return port


def wait_for_master(uri, proc, timeout=30.0):
    import xmlrpc.client
    end = time.time() + timeout
    while time.time() < end:
        if proc.poll() is not None:
            return False
        try:
            code, _, _ = xmlrpc.client.ServerProxy(uri).getPid('/check_param_docs')
            if code == 1:
                return True
        except OSError:
            pass
        time.sleep(0.2)
    return False


def stop(proc, grace=5.0):
    """SIGINT to the process group, then SIGKILL; reaps it."""
    if proc.poll() is None:
        try:
            os.killpg(proc.pid, signal.SIGINT)
            proc.wait(grace)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        except ProcessLookupError:
            pass
    if proc.returncode is None:
        proc.wait()


def run_nodelets(todo, env, uri, tmp):
    """{type: (set of names read, or None, log tail)} for every nodelet type of todo."""
    import xmlrpc.client
    master = xmlrpc.client.ServerProxy(uri)
    queue = []
    for kind in todo:
        for i, extra in enumerate([{}] + VARIANTS.get(kind, [])):
            queue.append((kind, '/param_docs_%s%s' % (kind.split('/')[1].lower(), '_%d' % i if i else ''),
                          dict(REQUIRED.get(kind, {}), **extra)))
    results, running = {}, []
    while queue or running:
        while queue and len(running) < PARALLEL:
            kind, ns, params = queue.pop(0)
            for key, value in params.items():
                master.setParam('/check_param_docs', ns + '/' + key, value)
            log = open(os.path.join(tmp, ns.strip('/') + '.log'), 'w+')
            proc = subprocess.Popen(['rosrun', 'nodelet', 'nodelet', 'standalone', kind, '__name:=' + ns.lstrip('/')],
                                    stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
            running.append((kind, ns, proc, log, time.time()))
        time.sleep(0.2)
        for item in list(running):
            kind, ns, proc, log, start = item
            log.flush()
            with open(log.name, errors='replace') as f:
                text = re.sub(r'\x1b\[[0-9;]*m', '', f.read())  # rosconsole's colours
            m = re.search(r'^DEBUG ros\.damn_common\.params: %s reads:(.*)$' % re.escape(ns), text, re.M)
            if m or proc.poll() is not None or time.time() - start > START_TIMEOUT:
                stop(proc)
                log.close()
                tail = '\n'.join(text.strip().splitlines()[-5:])
                read, tails = results.get(kind, (set(), []))
                if read is not None:
                    read = read | set(m.group(1).split()) if m else None
                results[kind] = (read, tails + ([] if m else ['%s: %s' % (ns, tail)]))
                running.remove(item)
    return results


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--junit')
    ap.add_argument('-v', '--verbose', action='store_true', help='also print the names each nodelet read')
    ap.add_argument('nodelet', nargs='*', help='only these (pkg/Type); default every one')
    args = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    todo = [(p, k) for p, k in nodelets(root) if not args.nodelet or k in args.nodelet]

    # Documentation: each nodelet's section, and the common section.
    docs, problems = {}, {}
    common = []
    common_lines = section_lines(sections(os.path.join(root, 'src', 'damn_behaviors', 'README.md')),
                                 lambda h: h.startswith(COMMON_SECTION))
    if common_lines is None:
        print('check_param_docs: no "%s" section in damn_behaviors/README.md' % COMMON_SECTION)
        return 1
    common = [pattern(t) for t in doc_tokens(common_lines)]
    for pkg, kind in todo:
        secs = sections(os.path.join(root, 'src', pkg, 'README.md'))
        lines = section_lines(secs, lambda h: '`%s`' % kind in h)
        if lines is None:
            problems[kind] = ['no section headed with `%s` in src/%s/README.md' % (kind, pkg)]
        else:
            docs[kind] = [pattern(t) for t in doc_tokens(lines)]

    # What the nodelets read.
    tmp = tempfile.mkdtemp(prefix='check_param_docs.')
    config = os.path.join(tmp, 'rosconsole.config')
    with open(config, 'w') as f:
        f.write('log4j.logger.ros.damn_common.params=DEBUG\n')
    port = free_port()
    uri = 'http://localhost:%d' % port
    env = dict(os.environ, ROS_MASTER_URI=uri, ROSCONSOLE_CONFIG_FILE=config,
               ROSCONSOLE_FORMAT='${severity} ${logger}: ${message}', ROSCONSOLE_STDOUT_LINE_BUFFERED='1',
               ROS_LOG_DIR=tmp)
    env.pop('ROS_NAMESPACE', None)
    started = time.time()
    core = subprocess.Popen(['roscore', '-p', str(port)], stdout=open(os.path.join(tmp, 'roscore.log'), 'w'),
                            stderr=subprocess.STDOUT, env=env, start_new_session=True)
    try:
        if not wait_for_master(uri, core):
            print('check_param_docs: roscore on port %d did not start (%s)' % (port, os.path.join(tmp, 'roscore.log')))
            return 1
        reads = run_nodelets([k for _, k in todo], env, uri, tmp)
    finally:
        stop(core, grace=10.0)

    # Compare.
    common_used = set()
    for pkg, kind in todo:
        if kind in problems:
            continue
        read, tails = reads[kind]
        if read is None:
            problems[kind] = ['no "reads:" line (did it start? is libdamn_common current?): '
                              + ' / '.join(tails).replace('\n', ' | ')]
            continue
        documented = docs[kind]
        if args.verbose:
            print('check_param_docs: %s reads: %s' % (kind, ' '.join(sorted(read))))
        applies = pkg in COMMON_APPLIES_TO
        stale = sorted('~' + tok for rx, tok in documented if not any(rx.match(n) for n in read))
        missing = []
        for name in sorted(read):
            if any(rx.match(name) for rx, _ in documented):
                continue
            hits = [tok for rx, tok in common if rx.match(name)] if applies else []
            if hits:
                common_used.update(hits)
            else:
                missing.append('~' + name)
        if applies:
            common_used.update(tok for rx, tok in common if any(rx.match(n) for n in read))
        problems[kind] = (['documented but not read (stale docs): ' + ', '.join(stale)] if stale else []) + \
                         (['read but not documented (missing docs): ' + ', '.join(missing)] if missing else [])
    if not args.nodelet:
        stale_common = sorted('~' + tok for _, tok in common if tok not in common_used)
        problems['damn_behaviors README: ' + COMMON_SECTION] = \
            ['documented but read by no behavior nodelet: ' + ', '.join(stale_common)] if stale_common else []

    failed = 0
    for name, probs in problems.items():
        print('check_param_docs: %s: %s' % (name, 'ok' if not probs else 'FAILED: ' + '; '.join(probs)))
        failed += bool(probs)
    print('check_param_docs: %d checks, %d failed, %.1f s' % (len(problems), failed, time.time() - started))
    if args.junit:
        os.makedirs(os.path.dirname(os.path.abspath(args.junit)), exist_ok=True)
        with open(args.junit, 'w') as f:
            f.write('<?xml version="1.0"?>\n<testsuite name="check_param_docs" tests="%d" failures="%d">\n'
                    % (len(problems), failed))
            for name, probs in problems.items():
                f.write('  <testcase classname="check_param_docs" name="%s">' % escape(name, {'"': '&quot;'}))
                if probs:
                    f.write('<failure message="%s"/>' % escape('; '.join(probs), {'"': '&quot;'}))
                f.write('</testcase>\n')
            f.write('</testsuite>\n')
    subprocess.run(['rm', '-rf', tmp])
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
