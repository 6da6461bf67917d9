"""The type stubs (__init__.pyi) name the same parameters, in the same order and kind, as the functions and
methods they describe, so an editor's completion matches what the package accepts."""
import ast
import inspect
import os

import blocksim

STUBS = os.path.join(os.path.dirname(blocksim.__file__), "__init__.pyi")


def stub_params(node):
    a = node.args
    names = [(p.arg, "positional") for p in a.posonlyargs + a.args]
    names += [(p.arg, "keyword") for p in a.kwonlyargs]
    return [n for n in names if n[0] != "self"]


def real_params(fn):
    kinds = {inspect.Parameter.KEYWORD_ONLY: "keyword"}
    return [(p.name, kinds.get(p.kind, "positional")) for p in inspect.signature(fn).parameters.values()
            if p.name != "self" and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]


def test_stub_signatures_match():
    tree = ast.parse(open(STUBS, encoding="utf-8").read())
    checked = 0
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            assert stub_params(node) == real_params(getattr(blocksim, node.name)), node.name
            checked += 1
        elif isinstance(node, ast.ClassDef) and hasattr(blocksim, node.name):
            cls = getattr(blocksim, node.name)
            for m in node.body:
                if isinstance(m, ast.FunctionDef) and not m.decorator_list and not m.name.startswith("__"):
                    assert stub_params(m) == real_params(getattr(cls, m.name)), "%s.%s" % (node.name, m.name)
                    checked += 1
    assert checked >= 20
    for name in blocksim.__all__:
        assert ("def %s(" % name in open(STUBS).read()) or ("class %s" % name in open(STUBS).read()), name
