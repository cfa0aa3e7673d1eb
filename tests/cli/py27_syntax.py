"""Fails on Python source that Python 2.7 cannot run as Python 3 does: py27_syntax.py FILE...

Debian has no Python 2, so the file is read with Python 3's parser and its syntax tree and
tokens are walked. Three kinds of finding, each printed as FILE:LINE: WHAT:

1. syntax Python 2.7's grammar lacks (it would not compile there): f-strings, annotations,
   keyword-only and positional-only parameters, nonlocal, yield from, async and await, the
   walrus, match, except*, raise ... from, the @ operator, starred assignment targets and
   starred items in displays, more than one * or ** in a call (or * after **, a positional
   argument after *, a comma after the last *x or **x), ** in dict displays, return with a
   value in a generator, decorators other than a dotted name or its call, parenthesised
   context managers, ... outside a subscript, the rb'' prefix, underscores in numbers,
   non-ASCII identifiers, __future__ features 2.7 does not know;
2. code that compiles under both but means something else in 2.7: print and / without their
   __future__ import, unicode_literals (naoqi wants native strings), exec (a statement
   there), input() (evaluates its text there), super() without arguments, a class without a
   base (old-style there), isinstance(..., str) or (..., int) (json gives unicode, and long
   for large numbers), bytes(x) (str(x) there), round(x) (a float there), `except OSError`
   without IOError (2.7's open raises IOError), non-ASCII bytes without a coding line, and
   non-ASCII string literals (bytes in 2.7, which break when joined to json's unicode);
3. what the standard library of 2.7 lacks, among the modules these scripts use: the builtins
   and exceptions added in Python 3, print(flush=...), open(encoding=...) (io.open has it),
   max/min(default=...), makedirs(exist_ok=...), sys.stdout.buffer, and module functions
   such as math.isfinite and time.monotonic.

Exit status 0 when no file has a finding, 1 otherwise, 2 when a file cannot be parsed.
"""
import ast
import io
import re
import sys
import tokenize

FUTURE_27 = {"nested_scopes", "generators", "division", "absolute_import", "with_statement",
             "print_function", "unicode_literals"}
NEW_BUILTINS = {
    "ascii", "breakpoint", "exec", "aiter", "anext",
    "BlockingIOError", "BrokenPipeError", "ChildProcessError", "ConnectionError",
    "ConnectionAbortedError", "ConnectionRefusedError", "ConnectionResetError",
    "FileExistsError", "FileNotFoundError", "InterruptedError", "IsADirectoryError",
    "NotADirectoryError", "PermissionError", "ProcessLookupError", "TimeoutError",
    "RecursionError", "ModuleNotFoundError", "StopAsyncIteration", "ResourceWarning",
    "EncodingWarning", "ExceptionGroup", "BaseExceptionGroup"}
NEW_ATTRIBUTES = {
    "math": {"isfinite", "inf", "nan", "isclose", "gcd", "tau", "prod", "dist", "comb", "perm",
             "isqrt", "lcm", "nextafter", "ulp", "remainder", "log2"},
    "time": {"monotonic", "perf_counter", "process_time", "time_ns", "monotonic_ns",
             "perf_counter_ns", "get_clock_info", "thread_time"},
    "os": {"replace", "scandir", "cpu_count", "get_terminal_size", "fspath", "PathLike",
           "makedirs_exist_ok", "get_blocking", "set_blocking"},
    "shutil": {"which", "disk_usage", "get_terminal_size"},
    "subprocess": {"run", "DEVNULL", "CompletedProcess", "SubprocessError", "TimeoutExpired"},
    "json": {"JSONDecodeError"},
    "signal": {"Signals", "Handlers", "pthread_kill", "pthread_sigmask", "sigwait",
               "sigtimedwait", "valid_signals", "raise_signal", "strsignal"},
    "sys": {"getfinalizing", "is_finalizing", "implementation", "thread_info"},
    "io": {"text_encoding"},
    "argparse": {"BooleanOptionalAction"},
}
NEW_KEYWORDS = {"print": {"flush"}, "open": {"encoding", "errors", "newline", "closefd", "opener"},
                "max": {"default"}, "min": {"default"}}
PREFIX_27 = re.compile(r"^(|[uU]|[bB]|[rR]|[uU][rR]|[bB][rR])$")


def own_nodes(func):
    """The nodes of a function's body, without those of the functions and classes in it."""
    todo = list(func.body)
    while todo:
        node = todo.pop()
        yield node
        if not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef, ast.Lambda)):
            todo.extend(ast.iter_child_nodes(node))


class Checker(ast.NodeVisitor):
    def __init__(self, path, source, tree):
        self.path, self.source, self.findings = path, source, []
        self.future = set()
        self.slices = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.Subscript):
                for sub in ast.walk(node.slice):
                    self.slices.add(id(sub))
            if isinstance(node, ast.ImportFrom) and node.module == "__future__":
                self.future.update(a.name for a in node.names)

    def flag(self, node, what):
        self.findings.append((getattr(node, "lineno", 0), what))

    # 1. grammar
    def visit_JoinedStr(self, node):
        self.flag(node, "f-string")

    def visit_AnnAssign(self, node):
        self.flag(node, "variable annotation")
        self.generic_visit(node)

    def check_arguments(self, node, args):
        if args.kwonlyargs:
            self.flag(node, "keyword-only parameter %s" % args.kwonlyargs[0].arg)
        if getattr(args, "posonlyargs", []):
            self.flag(node, "positional-only parameters (/)")
        every = list(getattr(args, "posonlyargs", [])) + args.args + args.kwonlyargs
        every += [a for a in (args.vararg, args.kwarg) if a is not None]
        for a in every:
            if a.annotation is not None:
                self.flag(node, "annotation of parameter %s" % a.arg)

    def visit_FunctionDef(self, node):
        self.check_arguments(node, node.args)
        own = list(own_nodes(node))
        if any(isinstance(n, (ast.Yield, ast.YieldFrom)) for n in own):
            for n in own:
                if isinstance(n, ast.Return) and n.value is not None:
                    self.flag(n, "return with a value in a generator")
        if node.returns is not None:
            self.flag(node, "return annotation of %s" % node.name)
        for d in node.decorator_list:
            self.check_decorator(d)
        self.generic_visit(node)

    def visit_Lambda(self, node):
        self.check_arguments(node, node.args)
        self.generic_visit(node)

    def visit_AsyncFunctionDef(self, node):
        self.flag(node, "async def")
        self.generic_visit(node)

    def visit_Await(self, node):
        self.flag(node, "await")
        self.generic_visit(node)

    def visit_AsyncFor(self, node):
        self.flag(node, "async for")
        self.generic_visit(node)

    def visit_AsyncWith(self, node):
        self.flag(node, "async with")
        self.generic_visit(node)

    def visit_comprehension(self, node):
        if node.is_async:
            self.flag(node.target, "async comprehension")
        self.generic_visit(node)

    def visit_Nonlocal(self, node):
        self.flag(node, "nonlocal")

    def visit_YieldFrom(self, node):
        self.flag(node, "yield from")
        self.generic_visit(node)

    def visit_NamedExpr(self, node):
        self.flag(node, "assignment expression (:=)")
        self.generic_visit(node)

    def visit_Match(self, node):
        self.flag(node, "match statement")
        self.generic_visit(node)

    def visit_TryStar(self, node):
        self.flag(node, "except*")
        self.generic_visit(node)

    def visit_Raise(self, node):
        if node.cause is not None:
            self.flag(node, "raise ... from")
        self.generic_visit(node)

    def visit_BinOp(self, node):
        if isinstance(node.op, ast.MatMult):
            self.flag(node, "the @ operator")
        if isinstance(node.op, ast.Div) and "division" not in self.future:
            self.flag(node, "/ without from __future__ import division (integer division in 2.7)")
        if isinstance(node.op, ast.Mod) and isinstance(node.left, ast.Constant) and \
                isinstance(node.left.value, (str, bytes)):
            text = node.left.value if isinstance(node.left.value, str) else node.left.value.decode("latin-1")
            if re.search(r"%[-#0 +]*[0-9*]*(\.[0-9*]+)?a", text.replace("%%", "")):
                self.flag(node, "%a formatting (Python 3 only)")
        self.generic_visit(node)

    def visit_AugAssign(self, node):
        if isinstance(node.op, ast.MatMult):
            self.flag(node, "the @= operator")
        if isinstance(node.op, ast.Div) and "division" not in self.future:
            self.flag(node, "/= without from __future__ import division")
        self.generic_visit(node)

    def visit_Starred(self, node):
        # a call's single *args is checked, and allowed, in visit_Call
        if not getattr(node, "_call_ok", False):
            self.flag(node, "starred target or display item (*x)")
        self.generic_visit(node)

    def visit_Dict(self, node):
        if any(k is None for k in node.keys):
            self.flag(node, "** in a dict display")
        self.generic_visit(node)

    def visit_Call(self, node):
        starred = [i for i, a in enumerate(node.args) if isinstance(a, ast.Starred)]
        if len(starred) > 1:
            self.flag(node, "more than one * in a call")
        if starred and starred[0] != len(node.args) - 1:
            self.flag(node, "a positional argument after *args")
        if starred:
            node.args[starred[0]]._call_ok = True
        double = [i for i, k in enumerate(node.keywords) if k.arg is None]
        if len(double) > 1:
            self.flag(node, "more than one ** in a call")
        if double and double[0] != len(node.keywords) - 1:
            self.flag(node, "a keyword argument after **kwargs")
        if starred and double:
            star, dbl = node.args[starred[0]], node.keywords[double[0]].value
            if (star.lineno, star.col_offset) > (dbl.lineno, dbl.col_offset):
                self.flag(node, "*args after **kwargs")
        name = node.func.id if isinstance(node.func, ast.Name) else None
        if name in NEW_KEYWORDS:
            for k in node.keywords:
                if k.arg in NEW_KEYWORDS[name]:
                    self.flag(node, "%s(%s=...) (Python 3 only)" % (name, k.arg))
        if name == "bytes" and node.args:
            self.flag(node, "bytes(x) (str(x) in 2.7)")
        if name == "round" and len(node.args) == 1:
            self.flag(node, "round(x) (a float in 2.7: use int(round(x)))")
        if isinstance(node.func, ast.Attribute) and node.func.attr == "makedirs" and \
                any(k.arg == "exist_ok" for k in node.keywords):
            self.flag(node, "makedirs(exist_ok=...) (Python 3 only)")
        if name == "super" and not node.args:
            self.flag(node, "super() without arguments")
        if name == "input":
            self.flag(node, "input() (evaluates its text in 2.7: use raw_input)")
        if name == "isinstance" and len(node.args) == 2:
            kinds = node.args[1].elts if isinstance(node.args[1], ast.Tuple) else [node.args[1]]
            for kind in kinds:
                if isinstance(kind, ast.Name) and kind.id in ("str", "bytes", "int"):
                    self.flag(node, "isinstance(..., %s): in 2.7 %s" % (kind.id, {
                        "str": "json's strings are unicode", "bytes": "bytes is str",
                        "int": "a large number is a long"}[kind.id]))
        if isinstance(node.func, ast.Attribute) and node.func.attr == "format_map":
            self.flag(node, "str.format_map (Python 3 only)")
        if isinstance(node.func, ast.Attribute) and node.func.attr == "format" and \
                isinstance(node.func.value, ast.Constant) and isinstance(node.func.value.value, str):
            if re.search(r"![a]", node.func.value.value):
                self.flag(node, "!a conversion in a format string (Python 3 only)")
        self.generic_visit(node)

    def check_decorator(self, d):
        target = d.func if isinstance(d, ast.Call) else d
        while isinstance(target, ast.Attribute):
            target = target.value
        if not isinstance(target, ast.Name):
            self.flag(d, "decorator that is not a dotted name or its call")

    def visit_ClassDef(self, node):
        for d in node.decorator_list:
            self.check_decorator(d)
        if not node.bases and not node.keywords:
            self.flag(node, "class %s without a base (old-style in 2.7: write (object))" % node.name)
        if node.keywords:
            self.flag(node, "keyword in a class's bases (metaclass=...)")
        self.generic_visit(node)

    def visit_Constant(self, node):
        if node.value is Ellipsis and id(node) not in self.slices:
            self.flag(node, "... outside a subscript")
        if isinstance(node.value, str) and any(ord(c) > 127 for c in node.value):
            self.flag(node, "non-ASCII string literal (bytes in 2.7)")

    def visit_With(self, node):
        segment = ast.get_source_segment(self.source, node) or ""
        head = segment[4:].lstrip()
        if head.startswith("(") and len(node.items) > 1 or \
                head.startswith("(") and node.items and node.items[0].optional_vars is not None and \
                self.closes_after_as(head):
            self.flag(node, "parenthesised context managers")
        self.generic_visit(node)

    @staticmethod
    def closes_after_as(head):
        depth = 0
        for i, c in enumerate(head):
            depth += c in "([{"
            depth -= c in ")]}"
            if depth == 0:
                return " as " in head[:i]
        return False

    def visit_ImportFrom(self, node):
        if node.module == "__future__":
            for a in node.names:
                if a.name not in FUTURE_27:
                    self.flag(node, "from __future__ import %s (unknown to 2.7)" % a.name)
                if a.name == "unicode_literals":
                    self.flag(node, "unicode_literals (naoqi wants native strings)")
        self.generic_visit(node)

    def visit_ExceptHandler(self, node):
        names = node.type.elts if isinstance(node.type, ast.Tuple) else [node.type]
        ids = {n.id for n in names if isinstance(n, ast.Name)}
        if "OSError" in ids and "IOError" not in ids and "EnvironmentError" not in ids:
            self.flag(node, "except OSError without IOError (2.7's open raises IOError)")
        self.generic_visit(node)

    def visit_Name(self, node):
        if node.id == "print" and "print_function" not in self.future:
            self.flag(node, "print without from __future__ import print_function")
        if node.id in NEW_BUILTINS:
            self.flag(node, "%s (not in Python 2.7)" % node.id)

    def visit_Attribute(self, node):
        if node.attr == "buffer" and isinstance(node.value, ast.Attribute) and \
                node.value.attr in ("stdin", "stdout", "stderr"):
            self.flag(node, "%s.buffer (Python 3 only)" % node.value.attr)
        if isinstance(node.value, ast.Name) and node.attr in NEW_ATTRIBUTES.get(node.value.id, ()):
            self.flag(node, "%s.%s (not in Python 2.7)" % (node.value.id, node.attr))
        if not node.attr.isascii():
            self.flag(node, "non-ASCII identifier %s" % node.attr)
        self.generic_visit(node)

    def generic_visit(self, node):
        for field in ("name", "id", "arg"):
            value = getattr(node, field, None)
            if isinstance(value, str) and not value.isascii():
                self.flag(node, "non-ASCII identifier %s" % value)
        super(Checker, self).generic_visit(node)


def trailing_star_commas(tokens):
    """Lines where a parenthesised list ends with *x, or **x, (2.7's grammar has no comma there)."""
    frames = []  # per open bracket: [kind, first tokens of its items, expecting an item]
    prev = None
    lines = []
    for tok in tokens:
        if tok.type in (tokenize.NL, tokenize.NEWLINE, tokenize.COMMENT, tokenize.INDENT,
                        tokenize.DEDENT, tokenize.ENCODING):
            continue
        if frames and frames[-1][2]:
            frames[-1][1].append(tok.string)
            frames[-1][2] = False
        if tok.type == tokenize.OP and tok.string in "([{":
            frames.append([tok.string, [], True])
        elif tok.type == tokenize.OP and tok.string == "," and frames:
            frames[-1][2] = True
        elif tok.type == tokenize.OP and tok.string in ")]}" and frames:
            kind, items, _ = frames.pop()
            if kind == "(" and prev == "," and len(items) >= 2 and items[-2] in ("*", "**"):
                lines.append(tok.start[0])
        prev = tok.string
    return lines


def check_tokens(path, raw, findings):
    lines = raw.split(b"\n")
    if any(b > 127 for b in raw) and not any(
            re.match(rb"^[ \t\f]*#.*?coding[:=][ \t]*([-\w.]+)", ln) for ln in lines[:2]):
        findings.append((1, "non-ASCII bytes without a coding line in the first two lines"))
    tokens = list(tokenize.tokenize(io.BytesIO(raw).readline))
    for line in trailing_star_commas(tokens):
        findings.append((line, "a comma after *args or **kwargs"))
    for tok in tokens:
        if tok.type == tokenize.STRING:
            prefix = re.match(r"^[A-Za-z]*", tok.string).group(0)
            if not PREFIX_27.match(prefix):
                findings.append((tok.start[0], "string prefix %s" % prefix))
        elif tok.type == tokenize.NUMBER and "_" in tok.string:
            findings.append((tok.start[0], "underscore in the number %s" % tok.string))
        elif getattr(tokenize, "FSTRING_START", None) == tok.type:
            findings.append((tok.start[0], "f-string"))


def check(path):
    raw = open(path, "rb").read()
    source = raw.decode("utf-8")
    tree = ast.parse(source, path)
    checker = Checker(path, source, tree)
    checker.visit(tree)
    findings = checker.findings
    check_tokens(path, raw, findings)
    return sorted(set(findings))


def main(paths):
    status = 0
    for path in paths:
        try:
            findings = check(path)
        except (SyntaxError, UnicodeDecodeError) as e:
            print("%s: cannot be parsed: %s" % (path, e))
            return 2
        for line, what in findings:
            print("%s:%d: %s" % (path, line, what))
        if findings:
            status = 1
        else:
            print("%s: Python 2.7 and 3" % path)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
