"""Student-side helpers shipped with every exercise notebook: drawing, widgets, feedback checks.

It never contains a graded computation: widgets take the kinematics functions they show as
arguments and only draw.
"""
