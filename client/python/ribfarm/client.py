"""ribfarm.Client: the `ribfarm` command's requests from Python, over the coordinator's own
protocol (proto/ribfarm.proto on ZeroMQ, CURVE with the key files of `ribfarm keygen`).

    client = ribfarm.Client("tcp://127.0.0.1:7370")   # coordinator_key=, key= for CURVE
    job = client.submit("scene.rib", out_dir="frames")
    final = client.watch(job, progress=lambda s: print(s.tasks_done, "/", s.tasks_total))
    client.fetch(job, "here")

Statuses are ribfarm_pb2.JobStatus messages (fields as ribfarm.proto names them). A refusal
raises RibFarmError with the coordinator's words; no reply raises Unreachable with why.
"""
import os
import time

import zmq

from ribfarm import ribfarm_pb2 as pb
from ribfarm.coordinator_call import call_coordinator
from ribfarm.curve_keys import CurveClientKeys
from ribfarm.errors import RibFarmError, Unreachable
from ribfarm.job_source import is_safe_relative_path, referenced_files
from ribfarm.rib_output import StreamOutput, job_of_answer

ENDED = ("done", "failed", "cancelled")
FETCH_CHUNK = 0  # the coordinator's chunk size


def stuck(status):
    """A job paused by the coordinator for an error that needs a person (JobWatch.h)."""
    return status.state == "paused" and bool(status.error)


class Client:
    def __init__(self, endpoint=None, coordinator_key=None, key=None, timeout=10.0):
        """`endpoint` defaults to $RIBFARM_COORDINATOR, then tcp://127.0.0.1:7370; the key files
        (the coordinator's public key, this client's secret key) to $RIBFARM_COORDINATOR_KEY
        and $RIBFARM_KEY, as for the ribfarm command."""
        self.endpoint = endpoint or os.environ.get("RIBFARM_COORDINATOR") or "tcp://127.0.0.1:7370"
        # "A,B": coordinators on one PostgreSQL database, of which one leads; the one that
        # answered last is asked first.
        self._endpoints = [e.strip() for e in self.endpoint.split(",") if e.strip()]
        self._leader = self._endpoints[0]
        coordinator_key = coordinator_key or os.environ.get("RIBFARM_COORDINATOR_KEY")
        key = key or os.environ.get("RIBFARM_KEY")
        if bool(coordinator_key) != bool(key):
            raise RibFarmError("coordinator_key and key go together")
        self._curve = CurveClientKeys(coordinator_key, key) if key else None
        self.timeout = timeout
        self._context = zmq.Context.instance()

    def _call(self, **body):
        """The leader's reply. A standby's NotLeader sends the request on to the leader it names,
        or to the next coordinator given; one that does not answer is passed over, except for
        a submission, which it may have taken (as the ribfarm command does)."""
        envelope = pb.Envelope(**body)
        ask = [self._leader] + [e for e in self._endpoints if e != self._leader]
        asked, standbys = [], []
        unreachable = None
        while ask:
            endpoint = ask.pop(0)
            if endpoint in asked:
                continue
            asked.append(endpoint)
            try:
                reply = call_coordinator(self._context, endpoint, envelope, self.timeout, self._curve)
            except Unreachable as e:
                if "submit" in body or len(self._endpoints) == 1:
                    raise
                unreachable = e
                continue
            if reply.WhichOneof("body") != "not_leader":
                self._leader = endpoint
                return reply
            leader = reply.not_leader.leader
            standbys.append(f"{endpoint} stands by ({reply.not_leader.reason or 'not the leader'}"
                            f"{', the leader is ' + leader if leader else ''})")
            if leader and leader not in asked:
                ask.insert(0, leader)
        said = "; ".join(standbys + ([str(unreachable)] if unreachable else []))
        raise Unreachable(f"no coordinator of {','.join(self._endpoints)} leads: {said}")

    # ---- jobs ------------------------------------------------------------------------------

    def submit(self, path, files=None, **options):
        """Submits a RIB file with every file of its tree it refers to (and `files`, {path in
        the job: bytes}); returns the job id. Options as submit_rib's."""
        try:
            with open(path, "rb") as f:
                rib = f.read()
        except OSError as e:
            raise RibFarmError(f"{path}: cannot read the file ({e.strerror})") from None
        attached = referenced_files(rib, os.path.dirname(os.path.abspath(path)))
        attached.update(files or {})
        options.setdefault("name", os.path.basename(path))
        return self.submit_rib(rib, files=attached, source_name=path, **options)

    def submit_rib(self, rib, files=None, name="stdin", priority=0, frames="", buckets="auto", out_dir=None,
                   video=None, retries=None, max_task_seconds=0.0, source_name="<stream>"):
        """Submits RIB bytes (or a readable binary stream) as a job; returns its id.
        frames: "1-20,25" (all when empty); buckets: "auto" or "WxH" tiles a frame; out_dir:
        where relative Display names go (default: the current directory, absolute, as the
        coordinator sees it); video: a file the frames are appended to, in order."""
        if hasattr(rib, "read"):
            rib = rib.read()
        if isinstance(rib, str):
            rib = rib.encode()
        job = pb.JobSubmit(name=name, priority=priority, frames=frames, buckets=buckets,
                           out_dir=os.path.normpath(os.path.abspath(out_dir or ".")),
                           video=os.path.abspath(video) if video else "", source_name=source_name, rib=rib,
                           max_task_seconds=max_task_seconds)
        if retries is not None:
            job.retries = retries
        for path, data in (files or {}).items():
            if not is_safe_relative_path(path):
                raise RibFarmError(f'attached file "{path}": not a relative path inside the job')
            job.files.add(path=path, data=data)
        reply = self._call(submit=job).reply
        if reply.error:
            raise RibFarmError(f"job {reply.job_id} failed: {reply.error}")
        return reply.job_id

    def stream(self, rib, host="127.0.0.1", port=7371, token=None):
        """Sends RIB bytes (or a readable binary stream) to the coordinator's RIB port, as
        `ribfarm stream` does (only the RIB travels); returns the job id."""
        out = StreamOutput(f"ribfarm://{host}:{port}", token)
        if hasattr(rib, "read"):
            while True:
                chunk = rib.read(1 << 16)
                if not chunk:
                    break
                out.write(chunk)
        else:
            out.write(rib.encode() if isinstance(rib, str) else rib)
        return job_of_answer(out.close())

    def jobs(self):
        """Every job's JobStatus (without frames)."""
        return list(self._call(status=pb.JobRef(job_id=0)).jobs.jobs)

    def status(self, job):
        """One job's JobStatus with its frames."""
        found = self._call(status=pb.JobRef(job_id=job)).jobs.jobs
        if not found:
            raise RibFarmError(f"no job {job}")
        return found[0]

    def watch(self, job, progress=None, interval=0.2, timeout=None):
        """Follows a job until it ends (done, failed, cancelled, or stuck); calls
        progress(JobStatus) with the first status and each one that shows a change (state,
        frames, tasks, error). Returns the last JobStatus; TimeoutError after `timeout` s."""
        end = None if timeout is None else time.monotonic() + timeout
        shown = None
        while True:
            s = self.status(job)
            seen = (s.state, s.frames_done, s.frames_failed, s.frames_total, s.tasks_done, s.tasks_running,
                    s.tasks_total, s.error)
            if progress and seen != shown:
                progress(s)
                shown = seen
            if s.state in ENDED or stuck(s):
                return s
            if end is not None and time.monotonic() >= end:
                raise TimeoutError(f"job {job} is still {s.state} after {timeout} s")
            time.sleep(interval)

    def logs(self, job, frame=None):
        """A job's diagnostics and each failed attempt's error, as `ribfarm logs` prints them."""
        s = self.status(job)
        text = s.log
        if s.error:
            text += f"error: {s.error}\n"
        for f in s.frames:
            if frame is None or f.number == frame:
                text += "".join(f"frame {f.number}: {e}\n" for e in f.errors)
        return text

    def _control(self, job, action):
        reply = self._call(control=pb.JobControl(job_id=job, action=action)).reply
        if not reply.ok:
            raise RibFarmError(reply.error)

    def cancel(self, job):
        self._control(job, pb.JobControl.CANCEL)

    def pause(self, job):
        self._control(job, pb.JobControl.PAUSE)

    def resume(self, job):
        self._control(job, pb.JobControl.RESUME)

    def workers(self):
        """Every worker's WorkerInfo."""
        return list(self._call(list_workers=pb.WorkerListRequest()).workers.workers)

    # ---- files -----------------------------------------------------------------------------

    def _fetch(self, job, name="", offset=0):
        reply = self._call(fetch=pb.FetchRequest(job_id=job, name=name, offset=offset, max_bytes=FETCH_CHUNK)).fetched
        if reply.error:
            raise RibFarmError(reply.error)
        return reply

    def fetch(self, job, directory="."):
        """Copies a finished job's files (frames, video) into `directory`; returns their paths."""
        written = []
        for listed in self._fetch(job).files:
            if not is_safe_relative_path(listed.name):
                raise RibFarmError(f'the coordinator named a file outside the directory: "{listed.name}"')
            target = os.path.join(directory, listed.name)
            os.makedirs(os.path.dirname(target) or ".", exist_ok=True)
            temp = target + ".fetching"
            offset, size = 0, listed.size
            try:
                with open(temp, "wb") as out:
                    while True:
                        chunk = self._fetch(job, listed.name, offset)
                        if len(chunk.files) != 1 or chunk.files[0].offset != offset:
                            raise RibFarmError(f"a chunk of {listed.name} out of order")
                        piece = chunk.files[0]
                        if not piece.data and offset < piece.size:
                            raise RibFarmError(f"{listed.name}: an empty chunk")
                        out.write(piece.data)
                        offset += len(piece.data)
                        size = piece.size  # the file as it is now
                        if offset >= size:
                            break
            except BaseException:
                if os.path.exists(temp):
                    os.remove(temp)
                raise
            os.replace(temp, target)
            written.append(target)
        return written
