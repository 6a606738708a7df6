"""One-line TypeErrors for calls that do not fit a native function's signature.

When a call's positional arguments do not match, pybind11 raises a TypeError that lists every signature of the
function and the arguments given, over four lines or more. Every native function and method is wrapped here so
that such a call raises one line instead, naming the argument and the type given, as the CLI names an option:

    render(): mesh: expected airbrush.Mesh, not str
    palette(): unexpected keyword 'sise' (did you mean 'size'?)
    from_dict(): missing the argument 'd'

The wrapper only reads pybind11's message (its signature line) after a call has failed, so a call that fits
costs one Python frame more and nothing else. Keyword arguments and values that pass the types are checked in
C++ (keywords.h), with the library's rules.
"""
import difflib
import functools
import re
import types

_PREFIXES = ("(): incompatible function arguments.", "(): incompatible constructor arguments.")
# The first signature of pybind11's list: "1. (self: T, x: int = 3) -> R", or "1. airbrush._native.T(x: int)"
# for a constructor.
_SIGNATURE = re.compile(r"^\s*1\. (?:[\w.]+)?\((.*)\)(?: -> .*)?$", re.M)
_METHOD_TYPES = (types.BuiltinFunctionType, types.BuiltinMethodType)


def _split_top_level(text):
    """`text` split at the commas outside brackets."""
    parts, depth, start = [], 0, 0
    for i, c in enumerate(text):
        if c in "[(":
            depth += 1
        elif c in "])":
            depth -= 1
        elif c == "," and depth == 0:
            parts.append(text[start:i].strip())
            start = i + 1
    if text[start:].strip():
        parts.append(text[start:].strip())
    return parts


def _parameters(message):
    """The first signature pybind11's message lists: (name, type, has_default, keyword_only) per parameter,
    and whether it takes **kwargs. None when the message holds no signature."""
    m = _SIGNATURE.search(message)
    if not m:
        return None
    params, keyword_only, var_kwargs = [], False, False
    for p in _split_top_level(m.group(1)):
        if p == "*":
            keyword_only = True
        elif p.startswith("**"):
            var_kwargs = True
        elif p.startswith("*"):
            keyword_only = True
        else:
            name, _, rest = p.partition(":")
            kind, _, default = rest.partition("=")
            params.append((name.strip(), kind.strip() or "object", bool(default.strip()), keyword_only))
    return params, var_kwargs


def _shown(kind):
    """A pybind11 type as a user reads it."""
    kind = kind.replace("airbrush._native.", "airbrush.")
    m = re.fullmatch(r"Optional\[(.*)\]", kind)
    if m:
        return _shown(m.group(1)) + " or None"
    m = re.fullmatch(r"List\[(.*)\]", kind)
    if m:
        return "a list of " + _shown(m.group(1))
    m = re.fullmatch(r"Tuple\[(.*)\]", kind)
    if m:
        return "(" + ", ".join(_shown(k) for k in _split_top_level(m.group(1))) + ")"
    if kind == "os.PathLike":
        return "a path"
    if kind.startswith("numpy.ndarray"):
        return "an array"
    return kind


def _fits(value, kind, native):
    """Whether `value` can be what pybind11 converts to `kind` (loosely: the point is to name the culprit)."""
    kind = kind.strip()
    m = re.fullmatch(r"Optional\[(.*)\]", kind)
    if m:
        return value is None or _fits(value, m.group(1), native)
    m = re.fullmatch(r"(List|Tuple)\[(.*)\]", kind)
    if m:
        if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
            return False
        items = _split_top_level(m.group(2))
        values = list(value)
        if m.group(1) == "List":
            return all(_fits(v, items[0], native) for v in values)
        return len(values) == len(items) and all(_fits(v, k, native) for v, k in zip(values, items))
    if kind == "str":
        return isinstance(value, (str, bytes))
    if kind == "int":
        return hasattr(value, "__index__") and not isinstance(value, bool)
    if kind == "float":
        return hasattr(value, "__float__") and not isinstance(value, (str, bytes))
    if kind == "bool":
        return isinstance(value, bool) or type(value).__name__ == "bool_"
    if kind == "dict":
        return isinstance(value, dict)
    if kind == "os.PathLike":
        return isinstance(value, str) or hasattr(value, "__fspath__")
    if kind.startswith("airbrush._native."):
        cls = getattr(native, kind.rsplit(".", 1)[1], None)
        return cls is None or isinstance(value, cls)
    return True  # object, arrays, callables: whatever the C++ side checks


def _type_name(value):
    cls = type(value)
    if cls.__module__.startswith("airbrush"):
        return "airbrush." + cls.__name__
    return cls.__name__


def diagnose(name, message, args, kwargs, native):
    """One line saying why `name(*args, **kwargs)` does not fit the signature in pybind11's `message`."""
    found = _parameters(message)
    if found is None:
        return f"{name}(): the arguments do not fit"
    params, var_kwargs = found
    positional = [p for p in params if not p[3]]
    if len(args) > len(positional):
        selves = 1 if positional and positional[0][0] == "self" else 0
        given = len(args) - selves
        if len(params) == selves:
            return f"{name}(): takes no arguments ({given} given)"
        if len(positional) == selves:
            return f"{name}(): takes keyword arguments only ({given} positional given)"
        return f"{name}(): takes at most {len(positional) - selves} positional arguments ({given} given)"
    bound = {p[0]: v for p, v in zip(positional, args)}
    names = [p[0] for p in params]
    for key, value in kwargs.items():
        if key in bound:
            return f"{name}(): got two values for '{key}'"
        if key not in names and not var_kwargs:
            near = difflib.get_close_matches(key, names, n=1)
            hint = f" (did you mean '{near[0]}'?)" if near else ""
            return f"{name}(): unexpected keyword '{key}'{hint}"
        bound[key] = value
    for pname, kind, _, _ in params:
        if pname in bound and not _fits(bound[pname], kind, native):
            return f"{name}(): {pname}: expected {_shown(kind)}, not {_type_name(bound[pname])}"
    for pname, _, has_default, _ in params:
        if pname not in bound and not has_default and pname != "self":
            return f"{name}(): missing the argument '{pname}'"
    for pname, kind, _, _ in params:
        value = bound.get(pname)
        if kind.endswith("int]") or kind == "int":
            if hasattr(value, "__index__") and not -2**31 <= value.__index__() < 2**31:
                return f"{name}(): {pname}: {value.__index__()} is out of range"
    signature = _SIGNATURE.search(message).group(1)
    if len(signature) > 120:
        signature = signature[:117] + "..."
    return f"{name}(): the arguments do not fit {name}({signature})"


def _wrapped(function, name, native, owner=""):
    @functools.wraps(function)
    def call(*args, **kwargs):
        try:
            return function(*args, **kwargs)
        except TypeError as e:
            message = str(e)
            if not message.startswith(tuple(name + p for p in _PREFIXES)):
                raise
            shown = owner if name == "__init__" else f"{owner}.{name}" if owner else name
            # A constructor's signature has no self: its arguments are the call's after self.
            one_line = diagnose(shown, message, args[1:] if name == "__init__" else args, kwargs, native)
        raise TypeError(one_line) from None

    return call


def install(native, modules):
    """Wraps every function of `modules` and every method of the classes in them."""
    for module in modules:
        for attr, value in list(vars(module).items()):
            if isinstance(value, _METHOD_TYPES):
                setattr(module, attr, _wrapped(value, attr, native))
            elif isinstance(value, type) and value.__module__.startswith("airbrush"):
                _install_class(value, native)


def _install_class(cls, native):
    for attr, value in list(vars(cls).items()):
        if attr.startswith("__") and attr != "__init__":
            continue
        if isinstance(value, staticmethod):
            setattr(cls, attr, staticmethod(_wrapped(value.__func__, attr, native, cls.__name__)))
        elif type(value).__name__ == "instancemethod":
            setattr(cls, attr, _wrapped(value.__func__, attr, native, cls.__name__))
