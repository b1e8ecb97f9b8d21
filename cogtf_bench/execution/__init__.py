"""How runs are executed: executors of independent jobs (local processes, Ray), their worker
processes, interrupts that stop them, and progress lines.

``interrupts``, ``progress`` < ``workers`` < ``ray_executor`` < ``executor``. Each module keeps
its own layer (docs/design.md §2), so this file imports nothing.
"""
