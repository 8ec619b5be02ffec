"""Lesson notebooks of the course (jupytext Markdown), built by ``make course``."""
