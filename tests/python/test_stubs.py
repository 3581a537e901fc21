#!/usr/bin/env python3
"""The type stubs (noc/_noc.pyi, beside the module that is imported) against the extension:
the same public names; for each class the same public members (properties as properties,
static methods as static methods); for each function and method the same parameters, in the
same order, with defaults in the same places (pybind11's signature in __doc__). A binding added,
renamed or given a parameter without its stub fails here. Environment: PYTHONPATH (the package)."""
import ast
import os
import re
import unittest

import noc
from noc import _noc

STUB = os.path.join(os.path.dirname(noc.__file__), "_noc.pyi")


def split_top(text):
    """`text` split at the commas outside brackets."""
    parts, depth, cur = [], 0, ""
    for ch in text:
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append(cur)
            cur = ""
        else:
            cur += ch
    if cur.strip():
        parts.append(cur)
    return [p.strip() for p in parts]


def runtime_params(obj, name):
    """[(parameter, has default)] from pybind11's first signature line, self left out."""
    doc = (obj.__doc__ or "").lstrip()
    m = re.match(re.escape(name) + r"\((.*)\) -> ", doc.splitlines()[0] if doc else "")
    if not m:
        raise AssertionError("%s: no pybind11 signature in its docstring: %r" % (name, doc[:80]))
    out = []
    for p in split_top(m.group(1)):
        pname = p.split(":")[0].split("=")[0].strip()
        if pname == "self":
            continue
        out.append((pname, "=" in p))
    return out


def stub_params(fn):
    a = fn.args
    names = [x.arg for x in a.posonlyargs + a.args]
    first_default = len(names) - len(a.defaults)
    out = [(n, i >= first_default) for i, n in enumerate(names)]
    out += [(x.arg, d is not None) for x, d in zip(a.kwonlyargs, a.kw_defaults)]
    return [p for p in out if p[0] != "self"]


def public(names):
    return {n for n in names if not n.startswith("_") or n in ("__init__", "__len__")}


class Stubs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(STUB, encoding="utf-8") as f:
            cls.tree = ast.parse(f.read(), STUB)
        cls.classes = {n.name: n for n in cls.tree.body if isinstance(n, ast.ClassDef)}
        cls.functions = {n.name: n for n in cls.tree.body if isinstance(n, ast.FunctionDef)}
        cls.values = {n.target.id for n in cls.tree.body
                      if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name)}
        cls.values |= {t.id for n in cls.tree.body if isinstance(n, ast.Assign)
                       for t in n.targets if isinstance(t, ast.Name)}

    def test_the_same_names(self):
        module = {n for n in dir(_noc) if not n.startswith("_")}
        stub = {n for n in set(self.classes) | set(self.functions) | self.values
                if not n.startswith("_")}
        self.assertEqual(stub - module, set(), "in the stubs, not the module")
        self.assertEqual(module - stub, set(), "in the module, not the stubs")
        self.assertIn("__version__", self.values)
        # The package re-exports every one of them.
        for n in module:
            self.assertIs(getattr(noc, n), getattr(_noc, n), n)

    def test_functions_take_the_stubs_parameters(self):
        for name, fn in self.functions.items():
            with self.subTest(function=name):
                self.assertEqual(stub_params(fn), runtime_params(getattr(_noc, name), name))

    def test_classes_have_the_stubs_members(self):
        base = set(dir(Exception))
        for cname, cls in self.classes.items():
            runtime = getattr(_noc, cname)
            with self.subTest(cls=cname):
                if issubclass(runtime, Exception):
                    self.assertEqual({b.id for b in cls.bases if isinstance(b, ast.Name)},
                                     {b.__name__ for b in runtime.__bases__})
                    continue
                members = {n.name: n for n in cls.body if isinstance(n, ast.FunctionDef)}
                own = public(n for n in dir(runtime) if n in runtime.__dict__)
                own -= {"__init__"} if "__init__" not in members else set()
                self.assertEqual(set(members), own, cname)
                for mname, fn in members.items():
                    attr = runtime.__dict__[mname]
                    decorators = {d.id for d in fn.decorator_list if isinstance(d, ast.Name)}
                    if "property" in decorators:
                        self.assertIsInstance(attr, property, "%s.%s" % (cname, mname))
                        continue
                    self.assertEqual("staticmethod" in decorators, isinstance(attr, staticmethod),
                                     "%s.%s" % (cname, mname))
                    target = getattr(runtime, mname)
                    self.assertEqual(stub_params(fn), runtime_params(target, mname),
                                     "%s.%s" % (cname, mname))
        del base


if __name__ == "__main__":
    unittest.main(verbosity=2)
