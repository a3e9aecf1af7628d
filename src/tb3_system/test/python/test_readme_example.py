"""The README's move_base example is examples/send_goals.py (which navigator.test runs against the simulator):
the code block must be the file's code, so that what users copy is what the tests run."""
import os
import re

WS = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", "..", ".."))


def test_readme_block_is_the_example():
    with open(os.path.join(WS, "README.md")) as f:
        readme = f.read()
    blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
    with open(os.path.join(WS, "examples", "send_goals.py")) as f:
        source = f.read()
    code = source.split('"""', 2)[2].lstrip("\n")  # after the shebang and the docstring
    assert code in blocks, "README.md has no python block equal to examples/send_goals.py's code"
