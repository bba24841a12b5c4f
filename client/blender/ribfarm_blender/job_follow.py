"""Follows a streamed job on the coordinator (ribfarm.Client, CURVE when key files are given)
and shows it in the scene's ribfarm settings: a timer in Blender's UI, a loop when Blender
runs without one (blender -b)."""
import time

import bpy

POLL_SECONDS = 0.5
_following = {}


def client_of(settings):
    from ribfarm import Client

    keys = {}
    if settings.coordinator_key or settings.key:
        keys = {"coordinator_key": bpy.path.abspath(settings.coordinator_key), "key": bpy.path.abspath(settings.key)}
    return Client(settings.coordinator, timeout=10.0, **keys)


def show(settings, status):
    total = max(status.tasks_total, 1)
    settings.progress = 100.0 * status.tasks_done / total
    settings.status = (f"job {status.job_id} {status.state}: {status.frames_done}/{status.frames_total} frames, "
                       f"{status.tasks_done}/{status.tasks_total} tasks" + (f"; {status.error}" if status.error else ""))


def _redraw():
    manager = bpy.context.window_manager
    for window in manager.windows if manager else []:
        for area in window.screen.areas:
            if area.type == "PROPERTIES":
                area.tag_redraw()


def ended(status):
    from ribfarm.client import ENDED, stuck

    return status.state in ENDED or stuck(status)


def follow(scene, job):
    """Shows job `job`'s progress until it ends; returns its last status when Blender has no UI
    (it waits), None when a timer follows it."""
    settings = scene.ribfarm
    settings.job = job
    client = client_of(settings)
    if bpy.app.background:
        while True:
            status = client.status(job)
            show(settings, status)
            print("ribfarm:", settings.status, flush=True)
            if ended(status):
                return status
            time.sleep(POLL_SECONDS)

    def tick():
        from ribfarm import RibFarmError

        try:
            status = client.status(job)
        except RibFarmError as e:
            settings.status = f"job {job}: {e}"
            _following.pop(scene.name, None)
            return None
        show(settings, status)
        _redraw()
        if ended(status):
            _following.pop(scene.name, None)
            return None
        return POLL_SECONDS

    stop()
    _following[scene.name] = tick
    bpy.app.timers.register(tick, first_interval=POLL_SECONDS)
    return None


def stop():
    for tick in _following.values():
        if bpy.app.timers.is_registered(tick):
            bpy.app.timers.unregister(tick)
    _following.clear()
