"""Planner benchmarks, as a cemrs plugin.

``cemrs generate`` writes problems of a documented family (``generate``); ``cemrs bench``
runs planners side by side on problems, each run in a process of its own, in this process's
children or on Dask (``runner``), checks every plan and writes runs.csv with a report, a
performance profile and a time-to-gap plot (``report``, ``summary``, ``plots``).
"""
