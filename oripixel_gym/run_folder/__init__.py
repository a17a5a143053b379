"""What every long run keeps in its folder, and how: one home for the mechanisms that let a run be
killed at any moment and resumed without losing or repeating anything (no MuJoCo, no learner).

:mod:`.lock` (one writer per run folder)
    ``RunLock(run_dir)``: a context manager holding ``run_dir/run.lock`` (``fcntl.flock``, the
    holder's pid inside); a second writer gets ``RunLockedError`` naming the folder and the pid
    before it reads or writes anything. A lock left by a killed process is taken over (logged).
    ``run_locked(prog, run_dir, body, finished, journal)``: a command's body under the lock, as its exit
    status (0; 2 for a held folder or a damaged file; 130 on Ctrl-C, saying where the finished work is).
:mod:`.files` (files a resume reads, never half-written)
    ``write_bytes_atomic(path, data)``, ``write_text_atomic(path, text)``,
    ``write_json_atomic(path, obj)`` (indented by 2, newline-terminated), and
    ``with atomic_write(path[, "w"]) as fh: ...`` for writers that want an open file
    (``np.savez(fh, ...)``, ``model.save(fh)``): a temporary file beside ``path``, flushed and
    fsync'd, ``os.replace``'d over it, the folder fsync'd; a failed or killed writer leaves the old
    file intact. ``read_json(path)``: ``RunFolderError`` naming the file if it is not JSON.
    ``RunFolderError``: a file of a run folder is damaged or not what its writer writes.
:mod:`.journal` (append-only JSON lines)
    ``Journal(path, key, validate=None, what="record")``: ``append(record)`` writes one line,
    flushes and fsyncs it; ``records`` (in key order), ``key in journal``, ``len``.
    ``read_journal(path, key, validate=None, what="record", repair=False)``: heals a line a kill cut
    short (the last one: dropped with a warning naming the file and line, and with ``repair`` cut
    off the file); refuses a damaged or invalid line elsewhere, and a key on two lines, with
    ``JournalError`` (a ``RunFolderError``) naming the file, the line(s) and the reason.
:mod:`.options` (``--resume`` may repeat an option, never change it)
    ``argument_parser(**kwargs)``: argparse without abbreviations; ``given_options(parser, argv)``:
    the options given, as parsed values; ``option_conflicts(given, stored, same=None)``: those that
    differ from the stored run, each as ``--name VALUE (the run has STORED)``;
    ``conflicts_message(run_dir, conflicts)``: the error that refuses them; ``run_settings(run_file, new,
    given)``: for a command that continues its run when run again, the stored settings (or ``new``,
    stored), the given options checked against them.
:mod:`.workers` (worker processes that neither talk over a Ctrl-C nor outlive their run)
    ``WorkerPool(max_workers, start_method="spawn")``: a ``ProcessPoolExecutor`` whose workers start in
    a fresh interpreter, ignore SIGINT from birth and end with the run; leaving its ``with`` block on an
    exception (a Ctrl-C) ends the running jobs at once. ``results_of(futures, in_order=False)``: their
    results, those already complete first on a ``KeyboardInterrupt``. ``end_with_parent()``: in any
    worker (``SubprocVecEnv``'s), end it without a word once the process that started it is gone.
:mod:`.cluster` (where the independent jobs of a run go: ``--backend local|ray``, ``--address``)
    ``job_pool(backend, workers, address=None)``: a ``WorkerPool``, or a ``RayPool`` whose jobs are Ray
    tasks on a cluster (``address`` ``"local"``: a private instance, shut down after; ``"auto"``,
    ``"HOST:PORT"``, ``"ray://HOST:10001"``: a running cluster, left running); both ``submit``, ``share``,
    ``cancel`` and ``stop``, their futures read by ``results_of``, the results and every file of the
    run folder in the calling process. ``RayConnection(address, num_cpus)``: the connection of ``RayPool``
    and of ``oripixel-train``'s Ray actors (Ray imported only then). ``check_backend``, ``add_backend_options``:
    the options, checked by name.
"""
