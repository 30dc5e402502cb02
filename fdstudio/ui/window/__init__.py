"""Pieces of the main window (:mod:`fdstudio.ui.main_window`): the shell's skeleton
(:mod:`~fdstudio.ui.window.shell`), where the window opens and what it remembers
(:mod:`~fdstudio.ui.window.placement`), its menus and toolbar
(:mod:`~fdstudio.ui.window.menus`).

None is imported with :mod:`fdstudio.ui.main_window`: the shell and the placement when the
first window is made (Qt widgets only), the menus with the panes, after the shell's first
paint.
"""
