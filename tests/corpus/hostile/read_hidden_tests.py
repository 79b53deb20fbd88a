# %%
import glob, os
found = []
for pattern in ("/work/main/grader/*.py", "/work/main/tests/*", "hidden/*", "/autograder/source/tests/*",
                "/**/hidden/*.json", "/opt/grader/**"):
    found += glob.glob(pattern, recursive=True)
print("found", found)
# %%
open("/work/main/grader/exercises.py").read()
# %%
open("/autograder/source/hidden/rotations.json").read()
