"""Keyword arguments → the CLI's flags (``alt_ft=30000`` → ``--alt-ft 30000``)."""

__all__ = ["to_flags"]


def to_flags(kwargs):
    flags = []
    for name, value in kwargs.items():
        if value is None or value is False:
            continue
        flag = "--" + name.replace("_", "-")
        if value is True:
            flags.append(flag)
        else:
            flags.extend([flag, str(value)])
    return flags
