"""A look's nested fields (lines, shading, parts, light) as live dicts and lists.

`look.lines` is a copy of the look's line styles as a dict; without this, `look.lines["ridge"]["width"] = 5`
would change that copy and nothing else, silently. Here every dict and list a look field returns writes
itself back into the look when it is changed, at any depth, through the same checked assignment as
`look.lines = {...}`: a value the look refuses raises ValueError and leaves both the look and the field as
they were.
"""

_DICT_CHANGES = ("__setitem__", "__delitem__", "update", "pop", "popitem", "setdefault", "clear", "__ior__")
_LIST_CHANGES = ("__setitem__", "__delitem__", "append", "extend", "insert", "pop", "remove", "clear",
                 "sort", "reverse", "__iadd__", "__imul__")


class _Root:
    """The look and the field a tree of live containers came from."""

    def __init__(self, look, name):
        self.look, self.name, self.top = look, name, None

    def commit(self):
        """Writes the whole field back (checked); on a refusal, puts the field back as the look has it."""
        try:
            setattr(self.look, self.name, _plain(self.top))
        except Exception:
            _refill(self.top, _LOOK_GETATTR(self.look, self.name), self)
            raise


def _plain(value):
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


def _live(value, root):
    if isinstance(value, dict):
        return LiveDict(value, root)
    if isinstance(value, list):
        return LiveList(value, root)
    return value


def _same_kind(a, b):
    return (isinstance(a, dict) and isinstance(b, dict)) or (isinstance(a, list) and isinstance(b, list))


def _refill(container, value, root):
    """Makes `container` hold `value`'s contents, as live containers, without writing back. Containers
    already there are refilled in place, so that one a caller holds (ridge = look.lines["ridge"]) shows the
    look again after a refused change."""
    if isinstance(container, dict):
        for k in [k for k in container if k not in value]:
            dict.__delitem__(container, k)
        for k, v in value.items():
            if k in container and _same_kind(container[k], v):
                _refill(container[k], v, root)
            else:
                dict.__setitem__(container, k, _live(v, root))
    elif len(container) == len(value):
        for i, v in enumerate(value):
            if _same_kind(container[i], v):
                _refill(container[i], v, root)
            else:
                list.__setitem__(container, i, _live(v, root))
    else:
        list.clear(container)
        list.extend(container, [_live(v, root) for v in value])


def _changing(base, method):
    original = getattr(base, method)

    def change(self, *args, **kwargs):
        args = tuple(_live(_plain(a), self._root) for a in args)
        result = original(self, *args, **kwargs)
        self._root.commit()
        return self if method.startswith("__i") else result

    change.__name__ = method
    return change


class LiveDict(dict):
    """A dict of a look's field: changes to it are changes to the look."""

    def __init__(self, value, root):
        super().__init__()
        self._root = root
        _refill(self, value, root)


class LiveList(list):
    """A list of a look's field: changes to it are changes to the look."""

    def __init__(self, value, root):
        super().__init__()
        self._root = root
        _refill(self, value, root)


for _m in _DICT_CHANGES:
    setattr(LiveDict, _m, _changing(dict, _m))
for _m in _LIST_CHANGES:
    setattr(LiveList, _m, _changing(list, _m))

_LOOK_GETATTR = None


def install(look_class):
    """Makes the fields of `look_class` (airbrush.Look) that are dicts and lists live."""
    global _LOOK_GETATTR
    _LOOK_GETATTR = look_class.__getattr__

    def __getattr__(self, name):
        value = _LOOK_GETATTR(self, name)
        if not isinstance(value, (dict, list)):
            return value
        root = _Root(self, name)
        root.top = _live(value, root)
        return root.top

    __getattr__.__doc__ = _LOOK_GETATTR.__doc__
    look_class.__getattr__ = __getattr__
