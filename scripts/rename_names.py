#!/usr/bin/env python3
"""Renames that make names say what they are, over the C++ and GLSL sources.

    python3 scripts/rename_names.py [ROOT] [--check]

ROOT is the repository root (default: this script's parent folder's parent). Rewrites *.h,
*.cpp and *.glsl under classify/ render/ widgets/ scene/ app/ tests/ bench/ in place (and, in
docs/*.md and README.md, only qualified names such as FrameSettings::light and the type names)
and prints what it changed per file; --check changes nothing and exits 1 if anything would change.
Idempotent: a second run finds nothing to do. String and character literals are never changed
(preset JSON keys, CLI words and script words stay); comments are.

(a) One casing for enumerators: the lower-case ones (widgets, app, classify's FeatureKind,
    bench's Case) become CamelCase like render's and classify's (ScalarType::U8,
    LightingModel::None). Qualified uses `Enum::name` and the enum bodies are rewritten.
(b) FrameSettings' two lights: `lighting` (Blinn-Phong coefficients and the light direction,
    type BlinnPhong) becomes `local_shading` (type ShadingSettings); `light` (half-angle shadows
    and translucency, type LightingSettings) becomes `global_light` (type GlobalLightSettings).
    RenderSettings::lighting (widgets) and the command line's LightingArgs keep their names: a
    `.lighting` is renamed only when a BlinnPhong member follows it or its object is declared
    FrameSettings in the same file (and under no other type there).
    Code written against the two former mode enums is carried over too: FrameMode becomes
    RenderMode, and RenderMode::post (preint, preclass, mip, iso) RenderMode::Post (...).
(c) classify/tf/optical_model.h cites the course notes' equations instead of a placeholder.
"""
import os
import re
import sys

FOLDERS = ["classify", "render", "widgets", "scene", "app", "tests", "bench"]
EXTENSIONS = (".h", ".cpp", ".glsl")

# (a) Enum name -> its lower-case enumerators. Two enums named Kind (app/gui/workbench.h) are
# listed together.
LOWER_CASE_ENUMS = {
    "FeatureKind": ["none", "boundary", "material"],                          # classify/analysis/probe.h
    "EditorDomain": ["value_opacity", "value_gradient"],                      # widgets/handles.h
    "HandleKind": ["body", "center", "width", "radius_s", "radius_g", "rotation", "opacity", "apex",
                   "top_left", "top_right", "cutoff", "edge_s_lo", "edge_s_hi", "edge_g_lo", "edge_g_hi",
                   "corner_lo_lo", "corner_hi_lo", "corner_lo_hi", "corner_hi_hi", "ramp_start",
                   "ramp_end"],                                               # widgets/handles.h
    "Channel": ["color", "opacity", "indirect", "shading"],                   # widgets/control_points.h
    "PvColorSpace": ["rgb", "hsv", "lab", "diverging", "step"],               # widgets/paraview_interpolation.h
    "Lighting": ["none", "shadows", "translucent"],                           # widgets/render_settings.h
    "RampAxis": ["value", "gradient"],                                        # widgets/widget.h
    "FeatureChoice": ["first", "boundary", "material"],                       # widgets/dual_domain.h
    "PresetFormat": ["tfwb", "paraview"],                                     # app/cmd_preset.cpp
    "Space": ["window", "editor_2d", "editor_1d", "item"],                    # app/gui/script.h
    "Arg": ["number", "integer", "word", "path", "text"],                     # app/gui/script.cpp
    "Tool": ["select", "gaussian", "triangle", "ramp", "box", "brush"],       # app/gui/workbench.h
    "Kind": ["none", "widget", "create", "point", "paint", "open", "save", "import_paraview"],  # app/gui/workbench.h
    "Case": ["preint_integrals", "preint_synchronous", "preint_background", "preclass_synchronous"],  # bench
    # Widgets' former RenderMode, now classify/render_mode.h's: for code written against the old enum.
    "RenderMode": ["post", "preint", "preclass", "mip", "iso"],
}

# (b)
# FrameMode: render's former mode enum (now RenderMode), for code written against it.
TYPE_RENAMES = {"BlinnPhong": "ShadingSettings", "LightingSettings": "GlobalLightSettings", "FrameMode": "RenderMode"}
BLINN_PHONG_MEMBERS = ["light_in_view", "ambient", "diffuse", "specular", "shininess"]
# Types whose objects have a `lighting` member of their own.
OTHER_LIGHTING_OWNERS = ["RenderSettings", "RenderArgs", "LightingArgs", "TfDocument", "Document"]

# (c) path -> [(old, new)]
TEXT_RENAMES = {
    os.path.join("classify", "tf", "optical_model.h"): [
        ("// alpha_D = 1 - exp(-tau D)   (opacity correction, seed eq. 1.x / 5.x)",
         "// alpha_D = 1 - exp(-tau D)   (the opacity A_i of a ray segment, seed eq. 2.7, from the discretised\n"
         "// volume rendering integral, eqs. 2.3-2.10; opacity correction, seed sec. 5.2, for slice spacings\n"
         "// other than l0)"),
    ],
}


def camel(name):
    parts = name.split("_")
    return "".join(p.upper() if re.fullmatch(r"\d+d", p) else p[:1].upper() + p[1:] for p in parts)


ENUMERATOR_RENAMES = [(enum, [(n, camel(n)) for n in names]) for enum, names in LOWER_CASE_ENUMS.items()]

LITERAL = re.compile(r'R"([^(\s]*)\(.*?\)\1"|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])+\'', re.S)
COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)


def split_literals(text):
    """The text as (is_literal, piece) pieces, comments kept with the code."""
    pieces, pos = [], 0
    while pos < len(text):
        lit = LITERAL.search(text, pos)
        com = COMMENT.search(text, pos)
        if com and (not lit or com.start() < lit.start()):  # a quote inside a comment is prose
            pieces.append((False, text[pos:com.end()]))
            pos = com.end()
        elif lit:
            before = text[max(0, lit.start() - 2):lit.start()]
            if text[lit.start()] == "'" and before[-1:].isalnum() and before not in ("u8",) and before[-1:] not in "uUL":
                pieces.append((False, text[pos:lit.start() + 1]))  # a digit separator (1'000) is code
                pos = lit.start() + 1
                continue
            pieces.append((False, text[pos:lit.start()]))
            pieces.append((True, lit.group(0)))
            pos = lit.end()
        else:
            pieces.append((False, text[pos:]))
            pos = len(text)
    return pieces


def rename_enum_bodies(code):
    """Enumerators in the declarations `enum class E { ... }` of the listed enums."""
    for enum, renames in ENUMERATOR_RENAMES:
        for m in reversed(list(re.finditer(r"\benum\s+class\s+" + enum + r"\b[^{;]*\{([^}]*)\}", code))):
            lines = []
            for line in m.group(1).split("\n"):
                cut = line.find("//")
                head, tail = (line, "") if cut < 0 else (line[:cut], line[cut:])
                for old, new in renames:
                    head = re.sub(r"\b" + old + r"\b", new, head)
                lines.append(head + tail)
            code = code[:m.start(1)] + "\n".join(lines) + code[m.end(1):]
    return code


def frame_settings_names(text):
    """Variables declared FrameSettings in `text` and under no type that has a `lighting` of its own."""
    declared = lambda types: set(re.findall(r"\b(?:" + "|".join(types) + r")\b(?:\s*(?:const|&|\*))*\s+(\w+)", text))
    return declared(["FrameSettings"]) - declared(OTHER_LIGHTING_OWNERS)


def rename_qualified(text):
    """What is safe in prose too: qualified enumerators and members, type names."""
    for enum, renames in ENUMERATOR_RENAMES:
        for old, new in renames:
            text = re.sub(r"\b" + enum + "::" + old + r"\b", enum + "::" + new, text)
    for old, new in TYPE_RENAMES.items():
        text = re.sub(r"\b" + old + r"\b", new, text)
    text = re.sub(r"\bFrameSettings::lighting\b", "FrameSettings::local_shading", text)
    return re.sub(r"\bFrameSettings::light\b", "FrameSettings::global_light", text)


def rename_code(code, names):
    code = rename_qualified(code)
    code = re.sub(r"\bShadingSettings(\s+)lighting\b", r"ShadingSettings\1local_shading", code)
    code = re.sub(r"\bGlobalLightSettings(\s+)light\b", r"GlobalLightSettings\1global_light", code)
    code = re.sub(r"(\.|->)lighting(?=\.(?:" + "|".join(BLINN_PHONG_MEMBERS) + r")\b)", r"\1local_shading", code)
    if names:
        code = re.sub(r"\b(" + "|".join(sorted(names)) + r")(\s*(?:\.|->)\s*)lighting\b", r"\1\2local_shading", code)
    # FrameSettings is the only type with a member `light` (light_direction, light_color differ).
    code = re.sub(r"(\.|->)light\b(?!\s*\()", r"\1global_light", code)
    return code


def rename_file(path, relative):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    out = rename_enum_bodies(text)
    names = frame_settings_names(out)
    out = "".join(piece if is_literal else rename_code(piece, names) for is_literal, piece in split_literals(out))
    for old, new in TEXT_RENAMES.get(relative, []):
        out = out.replace(old, new)
    return text, out


def rename_doc(path, relative):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return text, rename_qualified(text)


def changed_words(before, after):
    a, b = re.findall(r"[\w:.>-]+", before), re.findall(r"[\w:.>-]+", after)
    return sorted({f"{x} -> {y}" for x, y in zip(a, b) if x != y}) if len(a) == len(b) else ["(text)"]


def main(argv):
    check = "--check" in argv
    args = [a for a in argv if a != "--check"]
    root = os.path.abspath(args[0]) if args else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    jobs = []
    for folder in FOLDERS:
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, folder)):
            dirnames.sort()
            jobs += [(os.path.join(dirpath, n), rename_file) for n in sorted(filenames) if n.endswith(EXTENSIONS)]
    for dirpath, dirnames, filenames in os.walk(os.path.join(root, "docs")):
        dirnames.sort()
        jobs += [(os.path.join(dirpath, n), rename_doc) for n in sorted(filenames) if n.endswith(".md")]
    if os.path.exists(os.path.join(root, "README.md")):
        jobs.append((os.path.join(root, "README.md"), rename_doc))
    changed = 0
    for path, rename in jobs:
        relative = os.path.relpath(path, root)
        before, after = rename(path, relative)
        if before == after:
            continue
        changed += 1
        print(f"{relative}: {', '.join(changed_words(before, after))}")
        if not check:
            with open(path, "w", encoding="utf-8") as f:
                f.write(after)
    print(f"{changed} file(s) {'would change' if check else 'changed'}")
    return 1 if check and changed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
