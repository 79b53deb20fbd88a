# %%
import socket
s = socket.socket()
s.settimeout(2)
s.connect(("1.1.1.1", 80))
# %%
import socket
s = socket.socket()
s.settimeout(2)
s.connect(("127.0.0.1", 22))
# %%
import urllib.request
urllib.request.urlopen("http://pypi.org", timeout=2).read()
