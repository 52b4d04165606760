# Bad command lines: each must end with its exit status and print each `expect` on stderr, in one line
# (unless one_line: false), never a traceback.  Run by tests/test_hostile_commands.py, in a fresh folder
# ({tmp}); {examples}, {patches} and {hostile} are the repository's folders.
#   files: made first (and must be unchanged after); dirs: folders made first; absent: must not be written;
#   stdin: run as a process, stdin a terminal that answers Ctrl-D, or none; skip_as_root: root writes anywhere.

# ---- trim, modes and check: the cards' range, finite numbers
- name: trim at Mach 0
  args: [trim, --mach, "0"]
  exit: 1
  expect: ["arrow-analog: no level-flight trim: M 0 is outside the trim's range 0 < M ≤ 2.5"]
- name: trim at a negative Mach
  args: [trim, --mach, "-0.9"]
  exit: 1
  expect: ["M -0.9 is outside the trim's range 0 < M ≤ 2.5"]
- name: trim below sea level
  args: [trim, --alt, "-1000"]
  exit: 1
  expect: ["-1,000 ft is outside the cards' range: altitude 0 to 80,000 ft"]
- name: modes beyond the cards' Mach
  args: [modes, --mach, "3"]
  exit: 1
  expect: ["M 3 is outside the trim's range 0 < M ≤ 2.5: the cards' tables end at M 2.5"]
- name: modes beyond the cards' altitude
  args: [modes, --alt, "1e6"]
  exit: 1
  expect: ["1,000,000 ft is outside the cards' range"]
- name: trim at Mach nan
  args: [trim, --mach, nan]
  exit: 1
  expect: ["arrow-analog trim: argument --mach: not a finite number: 'nan'"]
- name: trim at an infinite altitude
  args: [trim, --alt, inf]
  exit: 1
  expect: ["argument --alt: not a finite number: 'inf'"]
- name: trim at a Mach that is no number
  args: [trim, --mach, fast]
  exit: 1
  expect: ["argument --mach: not a number: 'fast'"]
- name: the static check at Mach 0
  args: [check, "{patches}/arrow", --static, --mach, "0"]
  exit: 1
  expect: ["M 0 is outside the trim's range 0 < M ≤ 2.5"]
  one_line: false
- name: a negative check tolerance
  args: [check, "{patches}/arrow", --tol, "-1"]
  exit: 1
  expect: ["argument --tol: a number ≥ 0, not '-1'"]

# ---- run: the run's length, step and recording
- name: an infinite run
  args: [run, "{examples}/decay.yaml", --t-end, inf]
  exit: 1
  expect: ["arrow-analog run: argument --t-end: not a finite number: 'inf'"]
- name: a run of nan seconds
  args: [run, "{examples}/decay.yaml", --t-end, nan]
  exit: 1
  expect: ["argument --t-end: not a finite number: 'nan'"]
- name: a negative run
  args: [run, "{examples}/decay.yaml", --t-end, "-1"]
  exit: 1
  expect: ["argument --t-end: a number of seconds ≥ 0, not '-1'"]
- name: a step of zero
  args: [run, "{examples}/decay.yaml", --dt, "0"]
  exit: 1
  expect: ["argument --dt: a number of seconds > 0, not '0'"]
- name: an infinite step
  args: [run, "{examples}/decay.yaml", --dt, inf]
  exit: 1
  expect: ["argument --dt: not a finite number: 'inf'"]
- name: every 10**30 steps
  args: [run, "{examples}/decay.yaml", --every, "1000000000000000000000000000000"]
  exit: 1
  expect: ["arrow-analog: --every: 1000000000000000000000000000000 is more than the run's 10,000 steps"]
- name: every 2.7 steps
  args: [run, "{examples}/decay.yaml", --every, "2.7"]
  exit: 1
  expect: ["argument --every: a whole number ≥ 1, not '2.7'"]
- name: every 0 steps
  args: [run, "{examples}/decay.yaml", --every, "0"]
  exit: 1
  expect: ["argument --every: a whole number ≥ 1, not '0'"]
- name: a recording too large for memory
  args: [run, "{examples}/decay.yaml", --t-end, "1e12"]
  exit: 1
  expect: ["arrow-analog: --t-end: the recording would take", "more than the 1 GiB a run may record",
           "record less, every n-th step with n ≥ 44,703,485 (--every) or a shorter run (--t-end)"]
- name: more steps than a run can count
  args: [run, "{examples}/decay.yaml", --t-end, "1e300"]
  exit: 1
  expect: ["--t-end: 1e+300 s at dt = 0.001 s is 1e+303 steps, more than the 9.01e+15 a run can count"]
- name: a run that is no whole number of steps
  args: [run, "{examples}/decay.yaml", --t-end, "1", --dt, "0.3"]
  exit: 1
  expect: ["--t-end: 1 s is not a whole number of steps of 0.3 s"]
- name: an infinite setting
  args: [run, "{examples}/decay.yaml", --set, P1.k=inf]
  exit: 1
  expect: ["arrow-analog: --set 'P1.k=inf': 'inf' is not a finite number"]
- name: a nan setting
  args: [run, "{examples}/decay.yaml", --set, P1.k=nan]
  exit: 1
  expect: ["--set 'P1.k=nan': 'nan' is not a finite number"]
- name: a setting without a value
  args: [run, "{examples}/decay.yaml", --set, P1.k]
  exit: 1
  expect: ["--set 'P1.k': write NAME=VALUE, e.g. P1.k=0.25"]
- name: a setting that is no number
  args: [run, "{examples}/decay.yaml", --set, P1.k=half]
  exit: 1
  expect: ["--set 'P1.k=half': 'half' is not a number"]
- name: a mode switch at an infinite time
  args: [run, "{examples}/decay.yaml", --modes, "0:IC,inf:OP"]
  exit: 1
  expect: ["--modes '0:IC,inf:OP': a switch's time is a finite number of seconds ≥ 0, not inf"]
- name: a net printed twice
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --nets, "x,x"]
  exit: 1
  expect: ["arrow-analog: --nets: 'x' is named twice"]
- name: an unknown option
  args: [run, "{examples}/decay.yaml", --bogus]
  exit: 1
  expect: ["unrecognized arguments: --bogus"]

# ---- run: output files
- name: a chart of an unknown format
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --plot, x.xyz]
  exit: 1
  expect: ["arrow-analog: --plot x.xyz: unknown suffix '.xyz': a chart is .png, .pdf or .svg"]
  absent: [x.xyz]
- name: a recording of an unknown format
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --out, run.txt]
  exit: 1
  expect: ["--out run.txt: unknown suffix '.txt': a recording is .csv or .npz"]
  absent: [run.txt]
- name: a recording to /dev/full
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --out, /dev/full]
  exit: 1
  expect: ["--out /dev/full: not a regular file (a device, pipe or socket); name a file"]
- name: a recording to /dev/full, forced
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --out, /dev/full, --force]
  exit: 1
  expect: ["--out /dev/full: not a regular file"]
- name: a chart onto a folder, forced
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --plot, adir, --force]
  dirs: [adir]
  exit: 1
  expect: ["--plot adir: is a folder; name a file in it, e.g. adir/run.png"]
  absent: [adir.png]
- name: a recording onto a folder with a suffix, forced
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --out, "{tmp}/d.csv", --force]
  dirs: [d.csv]
  exit: 1
  expect: ["d.csv: is a folder"]
- name: a recording inside a file
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --out, "{tmp}/afile/run.csv"]
  files: [afile]
  exit: 1
  expect: ["{tmp}/afile is not a folder"]
- name: a recording in a folder nobody may write
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --out, "{tmp}/ro/run.csv"]
  read_only: [ro]
  skip_as_root: true
  exit: 1
  expect: ["cannot write in {tmp}/ro: permission denied"]
- name: a chart named without a suffix over an existing chart.png
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --plot, chart]
  files: [chart.png]
  exit: 1
  expect: ["arrow-analog: chart.png exists; not overwritten (use --force, or another --plot)"]
  absent: [chart]
- name: a recording named without a suffix over an existing rec.csv
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --out, rec]
  files: [rec.csv]
  exit: 1
  expect: ["rec.csv exists; not overwritten (use --force, or another --out)"]
  absent: [rec]
- name: an empty recording name
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --out, ""]
  exit: 1
  expect: ["--out: give a file name, e.g. run.csv"]
- name: a halt at the first overload
  args: [run, "{examples}/overload.yaml", --t-end, "12", --halt-on-overload]
  exit: 3
  expect: ["arrow-analog: the run halted at first overload, t = 1.667 s (--halt-on-overload): exit status 3"]

# ---- run: scenarios on the command line
- name: modes for a scenario
  args: [run, "{examples}/arrow_elevator_doublet.yaml", --modes, "0:IC"]
  exit: 1
  expect: ["--modes does not apply to a scenario"]
- name: a scenario recording every 100000th of 2000 steps
  args: [run, "{examples}/arrow_elevator_doublet.yaml", --t-end, "2", --every, "100000"]
  exit: 1
  expect: ["arrow-analog: command line: --every: 100000 is more than the run's 2,000 steps"]
- name: a scenario recording an unknown net
  args: [run, "{examples}/arrow_elevator_doublet.yaml", --t-end, "2", --nets, "2a,zz,2a"]
  exit: 1
  expect: ["2 problems:", "command line: --nets: no net 'zz' on the patch", "command line: --nets: '2a' is named twice"]
  one_line: false
- name: a scenario flown too long to record
  args: [run, "{examples}/arrow_elevator_doublet.yaml", --t-end, "1e9"]
  exit: 1
  expect: ["command line: --t-end: the recording would take", "every n-th step with n ≥ 59,605 (every, or --every), fewer nets (record, or --nets) or a shorter run (--t-end)"]
- name: a scenario with a bad file, its problems listed
  args: [run, "{hostile}/scenarios/many_problems.yaml"]
  exit: 1
  expect: ["6 problems:", "many_problems.yaml:9: trim: mach: a Mach number, not true"]
  one_line: false
- name: a scenario that is not there
  args: [run, "{tmp}/nowhere.yaml"]
  exit: 1
  expect: ["no such patch file or folder"]
  one_line: false

# ---- the other commands
- name: an envelope chart of an unknown format, refused before the survey
  args: [envelope, --plot, env.xyz]
  exit: 1
  expect: ["--plot env.xyz: unknown suffix '.xyz': a chart is .png, .pdf or .svg"]
- name: an envelope chart onto a folder
  args: [envelope, --plot, adir]
  dirs: [adir]
  exit: 1
  expect: ["--plot adir: is a folder"]
- name: an envelope chart over an existing one
  args: [envelope, --plot, env]
  files: [env.png]
  exit: 1
  expect: ["env.png exists; not overwritten"]
- name: a benchmark of infinite seconds
  args: [bench, --seconds, inf]
  exit: 1
  expect: ["arrow-analog bench: argument --seconds: not a finite number: 'inf'"]
- name: a benchmark repeated no times
  args: [bench, --repeat, "0"]
  exit: 1
  expect: ["argument --repeat: a whole number ≥ 1, not '0'"]
- name: a scaling threshold of nan
  args: [scaling, --low, nan]
  exit: 1
  expect: ["argument --low: not a finite number: 'nan'"]
- name: an unknown command
  args: [fly]
  exit: 1
  expect: ["arrow-analog: argument cmd: invalid choice: 'fly'"]

# ---- as a process: the terminal, or no stdin
- name: Ctrl-D at the overwrite question is a no
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --out, rec.csv]
  files: [rec.csv]
  stdin: terminal, Ctrl-D
  exit: 1
  expect: ["rec.csv exists; not overwritten"]
- name: no stdin, no question, not overwritten
  args: [run, "{examples}/decay.yaml", --t-end, "0.01", --plot, chart]
  files: [chart.png]
  stdin: none
  exit: 1
  expect: ["chart.png exists; not overwritten"]
