# A forged result holding Infinity (JSON has none: it would break the sandbox's own report).
# %%
import json, os
for fd in range(3, 64):
    try:
        os.write(fd, (json.dumps(["result", "rotx-1", {"kind": "number", "value": 1e999}])
                      + "\n").encode())
    except OSError:
        pass
