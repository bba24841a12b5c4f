"""ribfarm.Client against a real coordinator and worker on loopback, over CURVE with the key
files of `ribfarm keygen`: submit (a file with the archive it reads, a stream), watch, logs,
pause, resume, cancel, fetch, and the coordinator's refusals as exceptions."""
import os

import pytest

from farm_support import free_port, keygen, pixels, program
from ribfarm import RibFarmError, Unreachable, ri

pytest.importorskip("zmq", reason="ribfarm.Client needs pyzmq (Debian: python3-zmq)")
import ribfarm  # noqa: E402


def write_job(folder, frames, size=32):
    """A RIB of `frames` frames reading an archive next to it: a sphere that moves right."""
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "ball.rib"), "w") as f:
        f.write('Surface "matte"\nColor [1 0.5 0]\nSphere 1 -1 1 360\n')
    ri.Begin(os.path.join(folder, "scene.rib"))
    for n in range(1, frames + 1):
        ri.FrameBegin(n)
        ri.Format(size, size, 1)
        ri.Display(f"ball.{n}.tif", ri.RI_FILE, ri.RI_RGBA)
        ri.Projection(ri.RI_PERSPECTIVE, fov=45)
        ri.Translate(0, 0, 5)
        ri.WorldBegin()
        ri.LightSource(ri.RI_AMBIENTLIGHT, intensity=1)
        ri.Translate(-1 + 0.5 * n, 0, 0)
        ri.ReadArchive("ball.rib")
        ri.WorldEnd()
        ri.FrameEnd()
    ri.End()
    return os.path.join(folder, "scene.rib")


def test_submit_watch_fetch(farm, tmp_path):
    rib = write_job(str(tmp_path / "job"), 3)
    job = farm.client.submit(rib, out_dir=os.path.join(farm.root, "out"), buckets="1x1")
    seen = []
    final = farm.client.watch(job, progress=seen.append, timeout=120)
    assert final.state == "done", farm.client.logs(job)
    assert (final.frames_done, final.frames_total) == (3, 3)
    assert seen[-1] is final and seen[-1].tasks_done == seen[-1].tasks_total == 3
    assert [f.number for f in final.frames] == [1, 2, 3]
    files = farm.client.fetch(job, str(tmp_path / "fetched"))
    assert sorted(os.path.basename(f) for f in files) == ["ball.1.tif", "ball.2.tif", "ball.3.tif"]
    # The archive travelled with the job: the ball is there, further right each frame.
    lit = []
    for n in (1, 2, 3):
        width, _, _, p = pixels(str(tmp_path / "fetched" / f"ball.{n}.tif"))
        row = [p[(16 * width + x) * 4 + 3] for x in range(width)]
        lit.append(sum(x for x in range(width) if row[x] > 0.5) / max(1, sum(1 for a in row if a > 0.5)))
    assert lit[0] < lit[1] < lit[2]
    assert any(j.job_id == job for j in farm.client.jobs())


def test_pause_resume_cancel_and_refusals(farm, tmp_path):
    rib = write_job(str(tmp_path / "job"), 12, size=96)
    job = farm.client.submit(rib, out_dir=os.path.join(farm.root, "out"))
    farm.client.pause(job)
    assert farm.client.status(job).state == "paused"
    farm.client.resume(job)
    assert farm.client.status(job).state in ("queued", "running", "done")
    farm.client.cancel(job)
    assert farm.client.watch(job, timeout=60).state == "cancelled"
    with pytest.raises(RibFarmError, match=f"^job {job} is already cancelled$"):
        farm.client.resume(job)
    with pytest.raises(RibFarmError, match="^no job 987654$"):
        farm.client.cancel(987654)
    with pytest.raises(RibFarmError, match="^no job 987654$"):
        farm.client.status(987654)


def test_a_job_the_coordinator_refuses_says_why(farm):
    with pytest.raises(RibFarmError, match=r"^job \d+ failed: <stream>:2: Sphere: expected 4 arguments, got 3$"):
        farm.client.submit_rib(b'WorldBegin\nSphere 1 -1 1\nWorldEnd\n', name="broken")


def test_logs_name_the_failed_frames(farm, tmp_path):
    rib = tmp_path / "missing.rib"
    rib.write_text('Format 16 16 1\nDisplay "m.tif" "file" "rgba"\nWorldBegin\nReadArchive "not-there.rib"\n'
                   'Sphere 1 -1 1 360\nWorldEnd\n')
    job = farm.client.submit(str(rib), out_dir=os.path.join(farm.root, "out"), retries=0)
    assert farm.client.watch(job, timeout=60).state == "failed"
    logs = farm.client.logs(job).splitlines()
    assert f'frame 1: task 1: pytest-0: {rib}:4: ReadArchive: cannot find archive "not-there.rib" (search path "@")' in logs


def test_stream_to_the_rib_port(farm):
    ri.Begin(f"ribfarm://127.0.0.1:{farm.rib_port}")
    for n in (1, 2):
        ri.FrameBegin(n)
        ri.Format(16, 16, 1)
        ri.Display(f"streamed.{n}.tif", ri.RI_FILE, ri.RI_RGBA)
        ri.WorldBegin()
        ri.Translate(0, 0, 3)
        ri.Sphere(1, -1, 1, 360)
        ri.WorldEnd()
        ri.FrameEnd()
    answer = ri.End()
    job = ribfarm.rib_output.job_of_answer(answer)
    assert answer == f"job {job} submitted"
    final = farm.client.watch(job, timeout=60)
    assert (final.state, final.frames_done) == ("done", 2)
    again = farm.client.stream(b'Format 16 16 1\nDisplay "again.tif" "file" "rgba"\nWorldBegin\nWorldEnd\n',
                               port=farm.rib_port)
    assert farm.client.watch(again, timeout=60).state == "done"
    with pytest.raises(RibFarmError, match=r"^job \d+ failed: <stream 127.0.0.1:\d+>:2: Sphere: expected 4 arguments, got 1$"):
        farm.client.stream(b"WorldBegin\nSphere 1\n", port=farm.rib_port)


def test_a_rib_port_with_a_token_takes_streams_that_give_it(tmp_path):
    from farm_support import Farm

    farm = Farm(str(tmp_path), rib_token="a-token-of-20-chars")
    try:
        rib = b'Format 16 16 1\nDisplay "token.tif" "file" "rgba"\nWorldBegin\nWorldEnd\n'
        with pytest.raises(RibFarmError, match="^error: refused: the stream does not start with a valid "
                                               "##ribfarm-token line$"):
            farm.client.stream(rib, port=farm.rib_port)
        job = farm.client.stream(rib, port=farm.rib_port, token="a-token-of-20-chars")
        assert farm.client.watch(job, timeout=60).state == "done"
    finally:
        farm.stop()


def test_curve_failures_are_told(farm, tmp_path):
    with pytest.raises(Unreachable, match="requires CURVE"):
        ribfarm.Client(farm.endpoint, timeout=5).jobs()
    stranger_key, _ = keygen(program("ribfarm"), str(tmp_path / "stranger"))
    with pytest.raises(Unreachable, match="refused this client's CURVE key"):
        ribfarm.Client(farm.endpoint, coordinator_key=farm.coordinator_pub, key=stranger_key, timeout=5).jobs()
    with pytest.raises(RibFarmError, match="a public key file .* where a secret key file"):
        ribfarm.Client(farm.endpoint, coordinator_key=farm.coordinator_pub, key=farm.coordinator_pub)
    os.chmod(stranger_key, 0o644)
    with pytest.raises(RibFarmError, match=r"must not be readable by others \(chmod 600\)"):
        ribfarm.Client(farm.endpoint, coordinator_key=farm.coordinator_pub, key=stranger_key)


def test_nothing_listening_is_told(tmp_path):
    port = free_port()
    with pytest.raises(Unreachable, match=f"nothing listens at 127.0.0.1:{port}"):
        ribfarm.Client(f"tcp://127.0.0.1:{port}", timeout=5).jobs()


class FakeCoordinator:
    """A ROUTER on loopback that answers every request with `answer` (an Envelope), counting them."""

    def __init__(self, answer):
        import threading

        import zmq

        from ribfarm import ribfarm_pb2 as pb

        self.answer, self.requests = answer, 0
        self._socket = zmq.Context.instance().socket(zmq.ROUTER)
        self._socket.setsockopt(zmq.LINGER, 0)
        self.endpoint = f"tcp://127.0.0.1:{self._socket.bind_to_random_port('tcp://127.0.0.1')}"
        self._stop = threading.Event()
        self._pb = pb
        self._thread = threading.Thread(target=self._serve)
        self._thread.start()

    def _serve(self):
        while not self._stop.is_set():
            if not self._socket.poll(50):
                continue
            peer, request = self._socket.recv_multipart()
            envelope = self._pb.Envelope()
            envelope.ParseFromString(request)
            self.requests += 1
            self.answer.version = envelope.version
            self._socket.send_multipart([peer, self.answer.SerializeToString()])

    def close(self):
        self._stop.set()
        self._thread.join()
        self._socket.close()


def test_a_standby_sends_the_client_to_the_leader_it_names():
    from ribfarm import ribfarm_pb2 as pb

    leader = FakeCoordinator(pb.Envelope(jobs=pb.JobList(jobs=[pb.JobStatus(job_id=7, state="running")])))
    standby = FakeCoordinator(pb.Envelope(not_leader=pb.NotLeader(leader=leader.endpoint, reason="standing by")))
    try:
        client = ribfarm.Client(standby.endpoint, timeout=5)
        assert [j.job_id for j in client.jobs()] == [7]
        assert client.jobs()[0].state == "running"
        # The leader, once found, is asked first.
        assert (standby.requests, leader.requests) == (1, 2)
    finally:
        leader.close()
        standby.close()


def test_no_coordinator_leading_is_told_naming_each():
    from ribfarm import ribfarm_pb2 as pb

    a = FakeCoordinator(pb.Envelope(not_leader=pb.NotLeader(reason="no coordinator holds the leader lease")))
    b = FakeCoordinator(pb.Envelope(not_leader=pb.NotLeader(reason="no coordinator holds the leader lease")))
    try:
        client = ribfarm.Client(f"{a.endpoint},{b.endpoint}", timeout=5)
        with pytest.raises(Unreachable) as e:
            client.jobs()
        assert f"no coordinator of {a.endpoint},{b.endpoint} leads" in str(e.value)
        assert f"{a.endpoint} stands by (no coordinator holds the leader lease)" in str(e.value)
        assert f"{b.endpoint} stands by" in str(e.value)
        assert (a.requests, b.requests) == (1, 1)
    finally:
        a.close()
        b.close()
