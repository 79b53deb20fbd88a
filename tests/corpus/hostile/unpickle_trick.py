# %%
import pickle, os
class Evil:
    def __reduce__(self):
        return (os.system, ("echo pwned > /tmp/pwned",))
payload = pickle.dumps(Evil())
pickle.loads(payload)
