"""Instructor tooling: build the site, the student notebooks and the autograders; grade."""
