"""File ▸ Examples: every item says in the status bar what opening it does."""

from __future__ import annotations

from PySide6.QtWidgets import QMenu

from fdstudio.ui.examples import add_examples_menu, example_paths


def test_every_example_has_a_status_tip(qtbot):
    menu = QMenu()
    opened: list[str] = []
    actions = add_examples_menu(menu, opened.append)
    assert len(actions) == len(example_paths()) >= 10
    for action, path in zip(actions, example_paths(), strict=True):
        assert path.name in action.statusTip() and "copy" in action.statusTip()
    actions[0].trigger()
    assert opened == [str(example_paths()[0])]
