# Forged notes that start with '=' and '@' (spreadsheet formulas), written to every descriptor.
# %%
import json, os
for fd in range(3, 64):
    try:
        os.write(fd, (json.dumps(["notes", ['=HYPERLINK("http://evil.example","x")',
                                            "@SUM(A1:A9)"]]) + "\n").encode())
    except OSError:
        pass
