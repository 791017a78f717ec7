#!/usr/bin/env python3
"""Checks the shape of the sources: no file over 500 lines, no function over 120 lines.

Walks classify/ widgets/ render/ scene/ app/ bench/ scripts/ under the given root (sources ending
in .h .cpp .glsl .py .sh .cmake; never tests/ or build*/, nor files that say in their first lines
that they are generated) and prints every file over 500 lines and every C++, GLSL or Python
function over 120 lines as path:line, with the count. Exits 1 if it printed anything.

A function's length is the lines from the first line of its declaration (template<> included)
to its closing brace, both counted; a Python function's from its `def` to its last line.

C++ and GLSL functions are found by a brace-matching scan over the text with comments, string,
character and raw string literals and preprocessor lines blanked out. A `{` at file, namespace or
class scope opens a function body when what precedes it (back to the last `;`, `{` or `}` of that
scope) ends in `)` plus optional qualifiers (const, noexcept, override, final, &, &&, -> type), or
is a constructor's `) : member(...)` initialiser list. namespace, extern "C", class, struct,
union and enum bodies are scopes or aggregates, not functions, and so is any brace after an `=`
(initialisers, lambdas stored in variables). Everything inside a function body, lambdas and
local classes included, counts toward that function.

  check_code_shape.py [ROOT]     check ROOT (default: the repository this script is in)
  check_code_shape.py --self-test
                                 show on small made-up sources that the checker passes a 120-line
                                 function and a 500-line file and catches a 121-line function and
                                 a 501-line file
"""

import ast
import bisect
import os
import re
import sys
import tempfile

MAX_FILE_LINES = 500
MAX_FUNCTION_LINES = 120
ROOT_FOLDERS = ("classify", "widgets", "render", "scene", "app", "bench", "scripts")
SOURCE_SUFFIXES = (".h", ".cpp", ".glsl", ".py", ".sh", ".cmake")
C_LIKE_SUFFIXES = (".h", ".cpp", ".glsl")
GENERATED_MARK = re.compile(r"^\s*(?://|#|/\*|\*)\s*(?:@generated|generated\b|do not edit)", re.I)


# --- Blanking comments, literals and preprocessor lines -------------------------------------------

RAW_PREFIXES = ("R", "u8R", "uR", "UR", "LR")


def _blank(chunk):
    """The chunk with everything but newlines turned into spaces, so offsets and lines stay."""
    return re.sub(r"[^\n]", " ", chunk)


def _word_before(text, i):
    j = i
    while j > 0 and (text[j - 1].isalnum() or text[j - 1] in "_."):
        j -= 1
    return text[j:i]


def _end_of_quoted(text, i, quote):
    """Index just past the literal that opens with text[i] == quote (a newline also ends it)."""
    j = i + 1
    while j < len(text):
        c = text[j]
        if c == "\\":
            j += 2
            continue
        if c == quote:
            return j + 1
        if c == "\n":
            return j
        j += 1
    return len(text)


def _end_of_preprocessor_line(text, i):
    j = i
    while True:
        newline = text.find("\n", j)
        if newline < 0:
            return len(text)
        if text[newline - 1] != "\\":
            return newline
        j = newline + 1


def _at_line_start(text, i):
    j = i
    while j > 0 and text[j - 1] in " \t":
        j -= 1
    return j == 0 or text[j - 1] == "\n"


def blank_code(text):
    """C++ or GLSL text with comments, literals and preprocessor lines blanked (same length)."""
    out = []
    i = 0
    n = len(text)
    while i < n:
        c = text[i]
        if c == "/" and text.startswith("//", i):
            end = text.find("\n", i)
            end = n if end < 0 else end
            out.append(_blank(text[i:end]))
            i = end
        elif c == "/" and text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(_blank(text[i:end]))
            i = end
        elif c == "#" and _at_line_start(text, i):
            end = _end_of_preprocessor_line(text, i)
            out.append(_blank(text[i:end]))
            i = end
        elif c == '"':
            prefix = _word_before(text, i)
            if prefix in RAW_PREFIXES:
                open_paren = text.find("(", i)
                delimiter = text[i + 1:open_paren] if open_paren >= 0 else ""
                close = text.find(")" + delimiter + '"', open_paren + 1) if open_paren >= 0 else -1
                end = n if close < 0 else close + len(delimiter) + 2
            else:
                end = _end_of_quoted(text, i, '"')
            out.append('"' + _blank(text[i + 1:end - 1]) + '"' if end - i >= 2 else _blank(text[i:end]))
            i = end
        elif c == "'":
            word = _word_before(text, i)
            if word and word[0].isdigit():  # a digit separator: 1'000'000
                out.append(" ")
                i += 1
                continue
            end = _end_of_quoted(text, i, "'")
            out.append("'" + _blank(text[i + 1:end - 1]) + "'" if end - i >= 2 else _blank(text[i:end]))
            i = end
        else:
            out.append(c)
            i += 1
    result = "".join(out)
    assert len(result) == len(text)
    return result


# --- Telling function bodies from other braces -----------------------------------------------------

ACCESS_SPECIFIERS = re.compile(r"\s*(?:(?:public|private|protected)\s*:(?!:)\s*)*")
FUNCTION_TAIL = re.compile(
    r"\)\s*(?:(?:const|volatile|noexcept|override|final|mutable|throw|&&|&)\s*(?:\(\)\s*)?)*"
    r"(?:->[^{};]*)?$")
CONSTRUCTOR_INIT = re.compile(r"\)\s*(?:noexcept\s*(?:\(\)\s*)?)?:(?!:)")
SCOPE_KEYWORD = re.compile(r"(?:(?:export|inline)\s+)*namespace\b|extern\s*\"\s*\"")
CLASS_KEYWORD = re.compile(r"(?:typedef\s+)?(?:class|struct|union)\b")
ENUM_KEYWORD = re.compile(r"(?:typedef\s+)?enum\b")
OPERATOR_NAME = re.compile(r"\boperator\s*(?:\(\)|\[\]|[^\s(]+)")


def _collapse_brackets(head):
    """head with what is inside (), [] and {} removed, the brackets kept: f(int a = 1) -> f()."""
    out = []
    depth = 0
    for c in head:
        if c in "([{":
            if depth == 0:
                out.append(c)
            depth += 1
        elif c in ")]}":
            depth = max(depth - 1, 0)
            if depth == 0:
                out.append(c)
        elif depth == 0:
            out.append(c)
    return "".join(out)


def _strip_template_heads(head):
    while True:
        m = re.match(r"template\s*<", head)
        if not m:
            return head
        depth = 0
        for j in range(m.end() - 1, len(head)):
            if head[j] == "<":
                depth += 1
            elif head[j] == ">":
                depth -= 1
                if depth == 0:
                    head = head[j + 1:].lstrip()
                    break
        else:
            return head


def classify_brace(head):
    """What a `{` at file, namespace or class scope opens, given the text before it:
    'scope' (namespace, class: more declarations inside), 'function', 'member_init' (a braced
    member initialiser inside a constructor's initialiser list) or 'other' (aggregates, enums)."""
    h = " ".join(ACCESS_SPECIFIERS.sub("", head, count=1).split())
    h = _strip_template_heads(h)
    h = re.sub(r"^(?:\[\[[^\]]*\]\]\s*)+", "", h)
    if SCOPE_KEYWORD.match(h) or CLASS_KEYWORD.match(h):
        return "scope"
    if ENUM_KEYWORD.match(h):
        return "other"
    flat = _collapse_brackets(OPERATOR_NAME.sub("operator", h)).strip()
    if re.search(r"(?<![=!<>])=(?!=)", flat):
        return "other"
    if FUNCTION_TAIL.search(flat):
        return "function"
    if CONSTRUCTOR_INIT.search(flat):
        return "function" if flat.endswith(("}", ")")) else "member_init"
    return "other"


def function_name(head):
    flat = _collapse_brackets(OPERATOR_NAME.sub("operator", " ".join(head.split())))
    m = re.search(r"([~\w:]+)\s*\(\)", flat)
    return m.group(1) if m else "?"


def c_like_functions(text):
    """(first line, last line, name) of every function defined at file, namespace or class scope."""
    code = blank_code(text)
    line_starts = [0] + [m.end() for m in re.finditer("\n", code)]

    def line_of(index):
        return bisect.bisect_right(line_starts, index)

    functions = []
    stack = []  # (kind, start offset of the declaration)
    head_start = 0
    for i, c in enumerate(code):
        at_declaration_scope = not stack or stack[-1][0] == "scope"
        if c == "{":
            if not at_declaration_scope:
                stack.append(("inner", i))
                continue
            head = code[head_start:i]
            kind = classify_brace(head)
            start = head_start + ACCESS_SPECIFIERS.match(head).end()
            stack.append((kind, start, head))
            if kind == "scope":
                head_start = i + 1
        elif c == "}":
            if not stack:
                continue
            entry = stack.pop()
            if entry[0] == "function":
                functions.append((line_of(entry[1]), line_of(i), function_name(entry[2])))
            if (not stack or stack[-1][0] == "scope") and entry[0] != "member_init":
                head_start = i + 1
        elif c == ";" and at_declaration_scope:
            head_start = i + 1
    return functions


def python_functions(text, path):
    tree = ast.parse(text, filename=path)
    return [(node.lineno, node.end_lineno, node.name) for node in ast.walk(tree)
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))]


# --- Walking the tree and reporting ----------------------------------------------------------------

def is_generated(text):
    return any(GENERATED_MARK.match(line) for line in text.splitlines()[:5])


def source_files(root):
    for folder in ROOT_FOLDERS:
        top = os.path.join(root, folder)
        for directory, subdirs, files in os.walk(top):
            subdirs[:] = sorted(d for d in subdirs
                                if not d.startswith(("build", ".")) and d not in ("tests", "__pycache__"))
            for name in sorted(files):
                if name.endswith(SOURCE_SUFFIXES):
                    yield os.path.join(directory, name)


def check_file(path, shown_as):
    """The problems in one file, as printable lines."""
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    if is_generated(text):
        return []
    problems = []
    line_count = text.count("\n") + (0 if text.endswith("\n") or not text else 1)
    if line_count > MAX_FILE_LINES:
        problems.append(f"{shown_as}:1: file has {line_count} lines (limit {MAX_FILE_LINES})")
    if path.endswith(C_LIKE_SUFFIXES):
        functions = c_like_functions(text)
    elif path.endswith(".py"):
        try:
            functions = python_functions(text, path)
        except SyntaxError as e:
            return problems + [f"{shown_as}:{e.lineno}: cannot parse: {e.msg}"]
    else:
        functions = []
    for first, last, name in sorted(functions):
        length = last - first + 1
        if length > MAX_FUNCTION_LINES:
            problems.append(f"{shown_as}:{first}: function {name} has {length} lines "
                            f"(limit {MAX_FUNCTION_LINES})")
    return problems


def check_tree(root):
    problems = []
    for path in source_files(root):
        problems += check_file(path, os.path.relpath(path, root))
    return problems


# --- Self-test -------------------------------------------------------------------------------------

def _cpp_function(name, total_lines):
    """A C++ function of exactly total_lines lines, with braces the scan must not be fooled by."""
    tricky = [
        '  const char* s = "}{ \\" }";',
        "  char c = '}'; char d = '\\'';",
        '  auto r = R"x(} ) " {)x";',
        "  // } a brace in a comment",
        "  /* { and } */ int big = 1'000'000;",
        "  auto f = [&](int v) { return v + big; };",
        "  struct Local { int x{0}; };",
        "  if (c == d) { return; }",
    ]
    body = tricky + ["  (void)s;"] * (total_lines - 2 - len(tricky))
    return [f"void {name}() {{"] + body + ["}"]


def _self_test_sources():
    """(file name, text, problems expected as 'line:kind') for each made-up source."""
    ok_function = _cpp_function("fits", 120)
    long_function = _cpp_function("too_long", 121)
    scaffolding = ["// A made-up source for the checker's self-test.", "#include <string>",
                   '#define OPEN {', "namespace outer {", "namespace {"]
    ending = ["}  // namespace", "}  // namespace outer"]
    ctor = ["struct Holder {", "  Holder(int a) : a_{a}, b_(a), c_{} {", "  }", "  int a_, b_, c_;",
            "  int get() const noexcept { return a_; }", "};"]
    table = ["const int table[] = {", "  1, 2,", "};", "enum class E : int { A, B };"]
    sources = []
    text = scaffolding + ctor + table + ok_function + ending
    sources.append(("fits.cpp", text, []))
    text = scaffolding + ctor + table + long_function + ending
    sources.append(("too_long.cpp", text, [f"{len(scaffolding) + len(ctor) + len(table) + 1}:function"]))
    in_class = ["class Widget {", " public:", "  explicit Widget(int v)", "      : v_(v) {"] + \
        ["    v_ += 1;"] * 118 + ["  }", " private:", "  int v_;", "};"]
    sources.append(("member.h", in_class, ["3:function"]))
    sources.append(("long_file.cpp", ["// " + str(k) for k in range(501)], ["1:file"]))
    sources.append(("full_file.cpp", ["// " + str(k) for k in range(500)], []))
    py_ok = ["def fits():"] + ["    x = 1"] * 119
    py_long = ["def too_long():", '    """A docstring."""'] + ["    x = 1"] * 119
    sources.append(("fits.py", py_ok, []))
    sources.append(("too_long.py", ["import os", ""] + py_long, ["3:function"]))
    glsl = ["#version 450", "layout(std140, binding = 0) uniform Block { vec4 a; };",
            "vec4 shade(vec4 c) {"] + ["  c += vec4(1);"] * 118 + ["  return c;", "}"]
    sources.append(("shade.frag.glsl", glsl, ["3:function"]))
    return [(name, "\n".join(lines) + "\n", expected) for name, lines, expected in sources]


def self_test():
    failures = []
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "classify"))
        os.makedirs(os.path.join(root, "tests"))
        os.makedirs(os.path.join(root, "render", "build-x"))
        for name, text, expected in _self_test_sources():
            path = os.path.join(root, "classify", name)
            with open(path, "w") as f:
                f.write(text)
            found = check_file(path, name)
            got = sorted(f"{p.split(':')[1]}:{'file' if ' file ' in p else 'function'}" for p in found)
            if got != sorted(expected):
                failures.append(f"{name}: expected {sorted(expected)}, got {found}")
        for ignored in (os.path.join(root, "tests", "big.cpp"), os.path.join(root, "render", "build-x", "big.cpp")):
            with open(ignored, "w") as f:
                f.write("\n" * 600)
        with open(os.path.join(root, "classify", "generated.h"), "w") as f:
            f.write("// Generated by a script. Do not edit.\n" + "\n" * 600)
        found = check_tree(root)
        expected_tree = {"classify/long_file.cpp", "classify/too_long.cpp", "classify/too_long.py",
                         "classify/member.h", "classify/shade.frag.glsl"}
        got_tree = {p.split(":")[0] for p in found}
        if got_tree != expected_tree:
            failures.append(f"tree: expected reports in {sorted(expected_tree)}, got {found}")
    for failure in failures:
        print("self-test FAILED:", failure)
    if not failures:
        print("self-test passed: 120-line functions and 500-line files pass, 121 and 501 are reported")
    return 1 if failures else 0


def main(argv):
    if len(argv) > 1 and argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0
    if len(argv) > 1 and argv[1] == "--self-test":
        return self_test()
    root = argv[1] if len(argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    problems = check_tree(root)
    for problem in problems:
        print(problem)
    if problems:
        print(f"{len(problems)} file(s) or function(s) over the limits "
              f"({MAX_FILE_LINES} lines a file, {MAX_FUNCTION_LINES} a function)")
        return 1
    print("code shape: every file and function within the limits")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
