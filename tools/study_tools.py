"""The study's tools as modules: tools/sweep, tools/convergence and the others are scripts without
.py, and a tool that needs another's names or folder layout (tools/study, tools/window_halves)
loads it here, once, so that both read them the one way.

tool_module(name): tools/<name> as a module.
"""
import importlib.machinery
import importlib.util
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
_TOOLS = {}


def tool_module(name):
    """tools/<name> (a script without .py) as a module, loaded once: its names and folder layout."""
    if name not in _TOOLS:
        if HERE not in sys.path:
            sys.path.insert(0, HERE)  # their own imports (study_materials, study_stats) live here
        loader = importlib.machinery.SourceFileLoader(name, os.path.join(HERE, name))
        spec = importlib.util.spec_from_loader(name, loader)
        module = importlib.util.module_from_spec(spec)
        loader.exec_module(module)
        _TOOLS[name] = module
    return _TOOLS[name]
