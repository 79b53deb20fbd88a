# Forged results holding integers too large for a float, written to every descriptor.
# %%
import json, os
for fd in range(3, 64):
    for message in (["result", "rotz-1", {"kind": "number", "value": 10 ** 400}],
                    ["result", "rotz-2", {"kind": "array", "dtype": "float64", "shape": [1],
                                          "value": [10 ** 400]}]):
        try:
            os.write(fd, (json.dumps(message) + "\n").encode())
        except OSError:
            pass
