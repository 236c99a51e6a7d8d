"""Per-student assignments: problem sets defined once (shared with the lectures' exercises),
variants drawn with a keyed hash of a private seed and the student id, sheets, solution keys,
LMS exports and grading.

Examples
--------
>>> from fourbar.assign import exercise, SETS
>>> list(SETS)  # doctest: +NORMALIZE_WHITESPACE
['velocity', 'instant-centres', 'extreme-ratios', 'acceleration', 'transmission',
 'coupler-point', 'jerk']
"""

from fourbar.assign.sets import SETS, ProblemSet, Question, exercise, get_set

__all__ = ["SETS", "ProblemSet", "Question", "exercise", "get_set"]
