"""Student-side helpers shipped with every exercise notebook: drawing, widgets, feedback checks.

- ``kinlab.draw``: matplotlib drawings of frames, points, the 2R arm, the e-puck and workspaces,
  from data you pass in (axes as matrix columns, joint positions, poses).
- ``kinlab.widgets``: sliders over pictures of *your* functions, e.g.
  ``arm_widget(joint_positions_2r, 1.0, 0.7)`` with your own ``joint_positions_2r``.
- ``kinlab.checks``: the feedback behind ``grader.check``.

It never contains a graded computation: widgets take the kinematics functions they show as
arguments and only draw (``tests/test_kinlab_draw.py`` enforces this). Import the submodule you
need; importing ``kinlab`` alone loads nothing heavy (the grader imports ``kinlab.checks`` only).
"""
