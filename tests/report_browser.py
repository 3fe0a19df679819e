"""Headless Chromium through the DevTools protocol, for the report page tests.

Chromium talks the protocol over two pipes (--remote-debugging-pipe: it reads
commands on fd 3 and writes replies and events on fd 4, each message JSON ended
by a NUL byte), so this needs only python3's standard library and Debian's
chromium: no websocket module, no node, no network port.
"""

import base64
import fcntl
import json
import os
import select
import shutil
import subprocess
import tempfile
import time


SKIP = 77


def find_chromium():
    """The chromium program (FLYPATH_CHROMIUM, else chromium on PATH), or None."""
    return os.environ.get("FLYPATH_CHROMIUM") or shutil.which("chromium") or shutil.which(
        "chromium-browser")


class ProtocolError(RuntimeError):
    pass


class Browser:
    """One headless Chromium with one page (a tab), driven over the pipe."""

    def __init__(self, chromium, width=1400, height=1000, timeout=20.0):
        self.timeout = timeout
        self.events = []  # every event of the page's session, in order
        self._next_id = 0
        self._buffer = b""
        self._profile = tempfile.mkdtemp(prefix="flypath-chromium-")
        to_chromium_r, to_chromium_w = os.pipe()
        from_chromium_r, from_chromium_w = os.pipe()
        # Above the fds the child gets, so that the dup2 onto 3 and 4 cannot
        # overwrite one of them.
        keep_r = fcntl.fcntl(to_chromium_r, fcntl.F_DUPFD_CLOEXEC, 10)
        keep_w = fcntl.fcntl(from_chromium_w, fcntl.F_DUPFD_CLOEXEC, 10)
        os.close(to_chromium_r)
        os.close(from_chromium_w)

        def child_fds():
            os.dup2(keep_r, 3)
            os.dup2(keep_w, 4)

        self._process = subprocess.Popen(
            [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe",
             "--no-first-run", "--no-default-browser-check", "--disable-extensions",
             "--hide-scrollbars", "--force-device-scale-factor=1", "--lang=en-US",
             "--user-data-dir=" + self._profile, "--window-size=%d,%d" % (width, height),
             "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            preexec_fn=child_fds, close_fds=False)
        os.close(keep_r)
        os.close(keep_w)
        self._write = to_chromium_w
        self._read = from_chromium_r
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self._session = self.call("Target.attachToTarget",
                                  {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            self.call(domain + ".enable", session=True)
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False},
                  session=True)

    def close(self):
        try:
            self.call("Browser.close")
        except Exception:
            pass
        try:
            self._process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self._process.kill()
            self._process.wait()
        os.close(self._write)
        os.close(self._read)
        shutil.rmtree(self._profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _receive(self, deadline):
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise ProtocolError("no answer from chromium within %.0f s" % self.timeout)
            ready, _, _ = select.select([self._read], [], [], left)
            if ready:
                chunk = os.read(self._read, 1 << 20)
                if not chunk:
                    raise ProtocolError("chromium closed the pipe (exit code %s)" %
                                        self._process.poll())
                self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=False):
        """Sends one command and returns its result, keeping events seen meanwhile."""
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = self._session
        os.write(self._write, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + self.timeout
        while True:
            reply = self._receive(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise ProtocolError("%s: %s" % (method, reply["error"]))
                return reply.get("result", {})
            if "method" in reply:
                self.events.append(reply)

    def wait_for_event(self, method):
        deadline = time.monotonic() + self.timeout
        seen = len(self.events)
        while True:
            for event in self.events[seen:]:
                if event["method"] == method:
                    return event
            seen = len(self.events)
            self.events.append(self._receive(deadline))

    def evaluate(self, expression):
        """The value of a JavaScript expression in the page (awaited if a promise)."""
        result = self.call("Runtime.evaluate",
                           {"expression": expression, "returnByValue": True,
                            "awaitPromise": True}, session=True)
        if "exceptionDetails" in result:
            raise ProtocolError("%s: %s" % (expression, result["exceptionDetails"]))
        return result["result"].get("value")

    def open(self, url, ready_expression):
        """Navigates to url and waits until ready_expression is true."""
        self.call("Page.navigate", {"url": url}, session=True)
        self.wait_for_event("Page.loadEventFired")
        self.wait_until(ready_expression)

    def wait_until(self, ready_expression):
        """Polls until a JavaScript expression is true."""
        deadline = time.monotonic() + self.timeout
        while not self.evaluate(ready_expression):
            if time.monotonic() > deadline:
                raise ProtocolError("the page was not ready within %.0f s: %s" %
                                    (self.timeout, ready_expression))
            time.sleep(0.01)

    def errors(self):
        """Console errors, uncaught exceptions and failed loads the page reported."""
        found = []
        for event in self.events:
            method, params = event["method"], event.get("params", {})
            if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
                found.append("console.%s: %s" % (params["type"], " ".join(
                    str(a.get("value", a.get("description"))) for a in params.get("args", []))))
            elif method == "Runtime.exceptionThrown":
                details = params.get("exceptionDetails", {})
                found.append("exception: %s" % details.get("exception", {}).get(
                    "description", details.get("text")))
            elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
                found.append("log: %s %s" % (params["entry"].get("text"),
                                             params["entry"].get("url", "")))
        return found

    def key(self, key, code, key_code):
        for kind in ("keyDown", "keyUp"):
            self.call("Input.dispatchKeyEvent",
                      {"type": kind, "key": key, "code": code, "windowsVirtualKeyCode": key_code},
                      session=True)

    def click(self, x, y):
        for kind in ("mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent",
                      {"type": kind, "x": x, "y": y, "button": "left", "clickCount": 1},
                      session=True)

    def screenshot(self, file):
        data = self.call("Page.captureScreenshot", {"format": "png"}, session=True)["data"]
        with open(file, "wb") as f:
            f.write(base64.b64decode(data))
