# naokick's real-time set-up, done once before the loop (app/naokick/realtime_setup).

realtime:
  # Done once before the loop, each step reported; where the system refuses (no privileges on
  # a laptop) the step is warned about and skipped. See docs/timing.md.
  motion_priority: 40       # SCHED_FIFO 1-99 for the motion thread (LoLA's answer); 0: SCHED_OTHER
  vision_priority: 20       # SCHED_FIFO for the vision and planning thread, below motion; 0: OTHER
  motion_cpu: -1            # pin the motion thread to this CPU (vision then avoids it); -1: any
  lock_memory: true         # mlockall, so no page of the process is ever paged out or faulted in late
  prefault_stack_kib: 256   # the motion thread's stack touched once before the first tick
  overrun_budget_us: 1000   # a tick longer than this (frame in -> answer encoded) counts as an overrun
