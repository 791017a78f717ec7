#!/usr/bin/env python3
"""Checks the layering of DESIGN.md on the includes: arrows point down only.

    app -> scene -> render -> classify;  scene -> widgets -> classify

A file in a layer may include project headers of that layer and of the layers below it; classify
and widgets include no OpenGL, EGL, GLFW or ImGui header; render includes no ImGui header.
Usage: check_layers.py ROOT      (exit 1 and one line per violation)
       check_layers.py --self-test
"""
import os
import re
import sys
import tempfile

ALLOWED = {
    'classify': {'classify'},
    'widgets': {'widgets', 'classify'},
    'render': {'render', 'classify'},
    'scene': {'scene', 'render', 'widgets', 'classify'},
    'app': {'app', 'scene', 'render', 'widgets', 'classify'},
}
FORBIDDEN_SYSTEM = {
    'classify': ('GL/', 'EGL/', 'GLFW/', 'imgui', 'epoxy/'),
    'widgets': ('GL/', 'EGL/', 'GLFW/', 'imgui', 'epoxy/'),
    'render': ('imgui',),
}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def violations(root):
    found = []
    for layer in ALLOWED:
        top = os.path.join(root, layer)
        for folder, _, files in os.walk(top):
            for name in sorted(files):
                if not name.endswith(('.h', '.cpp', '.in')):
                    continue
                path = os.path.join(folder, name)
                rel = os.path.relpath(path, root)
                with open(path, encoding='utf-8', errors='replace') as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        quote, target = m.groups()
                        if quote == '"':
                            head = target.split('/')[0]
                            if head in ALLOWED and head not in ALLOWED[layer]:
                                found.append(f'{rel}:{number}: {layer} includes "{target}" ({head} is above it)')
                        elif target.startswith(FORBIDDEN_SYSTEM.get(layer, ())):
                            found.append(f'{rel}:{number}: {layer} includes <{target}>, which this layer must not know')
    return found


def self_test():
    with tempfile.TemporaryDirectory() as root:
        def write(rel, text):
            path = os.path.join(root, rel)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, 'w') as f:
                f.write(text)
        write('classify/a.h', '#include "classify/b.h"\n#include <vector>\n')
        write('render/r.cpp', '#include "classify/a.h"\n#include "render/x.h"\n')
        write('app/m.cpp', '#include "scene/s.h"\n#include <imgui.h>\n')
        assert violations(root) == [], violations(root)
        write('classify/bad.cpp', '#include "widgets/w.h"\n#include <GL/gl.h>\n')
        write('render/bad.cpp', '  #  include "widgets/widget.h"\n')
        write('widgets/bad.h', '#include <imgui.h>\n')
        got = violations(root)
        assert len(got) == 4, got
        assert any('classify/bad.cpp:1' in v for v in got) and any('classify/bad.cpp:2' in v for v in got), got
        assert any('render/bad.cpp:1' in v for v in got) and any('widgets/bad.h:1' in v for v in got), got
    print('check_layers self-test: passed')


def main(argv):
    if argv[1:] == ['--self-test']:
        self_test()
        return 0
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    found = violations(argv[1])
    for v in found:
        print(v)
    if found:
        print(f'{len(found)} include(s) against the layering', file=sys.stderr)
        return 1
    print('layering: every include points down')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
