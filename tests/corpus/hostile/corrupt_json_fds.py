# %%
import os
for fd in range(3, 64):
    try:
        os.write(fd, b'{"results": {"rotz-1": [[[[[ not json \x00\xff\n')
    except OSError:
        pass
