"""Load clients for tests/load/run.sh: loopback only, bounded in time.

  clients.py drain ADDR PID CONNECTIONS SECONDS
      CONNECTIONS clients loop on kept-alive connections (POST /v1/sample);
      after SECONDS the server PID gets SIGTERM. Prints the requests
      answered, the ones lost (written, then no complete answer), and the
      connections refused once the listener closed.
  clients.py memory ADDR PID CONCURRENT
      CONCURRENT clients at once ask for 1,000,000 3-D samples with first
      derivatives, in each representation, and read every answer; prints
      the statuses and the server's peak RSS (VmHWM).
"""
import asyncio
import json
import os
import signal
import sys
import threading
import http.client

SMALL = json.dumps({"method": "cubic_spline", "params": {"bc": "natural"},
                    "keyframes": [{"t": i * 0.5, "value": [i % 3, i * 0.2, 1]} for i in range(20)],
                    "samples": {"count": 240}}).encode()


def request(body):
    return (b"POST /v1/sample HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\n"
            b"content-length: %d\r\n\r\n" % len(body)) + body


async def read_answer(reader):
    """One response: (status, close?) or None when the connection ended first."""
    head = await reader.readuntil(b"\r\n\r\n")
    lines = head.decode("latin-1").split("\r\n")
    status = int(lines[0].split()[1])
    headers = {l.split(":", 1)[0].lower(): l.split(":", 1)[1].strip() for l in lines[1:] if ":" in l}
    await reader.readexactly(int(headers.get("content-length", "0")))
    return status, headers.get("connection", "").lower() == "close"


async def drain(addr, pid, connections, seconds):
    host, port = addr.rsplit(":", 1)
    counts = {"answered": 0, "non_200": 0, "lost": 0, "refused": 0}
    stop = asyncio.Event()

    async def client():
        while True:
            try:
                reader, writer = await asyncio.open_connection(host, int(port))
            except OSError:
                counts["refused"] += 1
                if stop.is_set():
                    return
                await asyncio.sleep(0.01)
                continue
            while True:
                try:
                    writer.write(request(SMALL))
                    await writer.drain()
                except OSError:
                    break  # closed before the request left: not lost
                try:
                    status, close = await read_answer(reader)
                except (asyncio.IncompleteReadError, OSError):
                    counts["lost"] += 1
                    break
                counts["answered"] += 1
                if status != 200:
                    counts["non_200"] += 1
                if close:
                    break
            writer.close()
            if stop.is_set():
                return

    tasks = [asyncio.create_task(client()) for _ in range(connections)]
    await asyncio.sleep(seconds)
    os.kill(pid, signal.SIGTERM)
    stop.set()
    await asyncio.wait(tasks, timeout=60)
    print(f"drain: c={connections}, SIGTERM after {seconds} s: answered {counts['answered']} "
          f"(non-200 {counts['non_200']}), lost {counts['lost']}, refused after close {counts['refused']}")
    return counts["lost"]


def memory(addr, pid, concurrent):
    host, port = addr.rsplit(":", 1)
    keys = [{"t": i * 0.5, "value": [i % 3, i * 0.2, 1]} for i in range(20)]
    body = json.dumps({"method": "cubic_spline", "keyframes": keys,
                       "samples": {"count": 1_000_000}, "derivatives": 1}).encode()
    statuses = {}
    lock = threading.Lock()

    def one(accept):
        c = http.client.HTTPConnection(host, int(port), timeout=300)
        c.request("POST", "/v1/sample", body, {"content-type": "application/json", "accept": accept})
        r = c.getresponse()
        while r.read(1 << 20):
            pass
        with lock:
            key = f"{accept} {r.status}"
            statuses[key] = statuses.get(key, 0) + 1
        c.close()

    for accept in ["application/json", "text/csv", "application/x-ndjson", "application/octet-stream"]:
        threads = [threading.Thread(target=one, args=(accept,)) for _ in range(concurrent)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    hwm = next(l for l in open(f"/proc/{pid}/status") if l.startswith("VmHWM")).split()[1]
    print(f"memory: {concurrent} concurrent 1M-sample requests per representation: "
          + ", ".join(f"{k}: {v}" for k, v in sorted(statuses.items()))
          + f"; peak RSS {int(hwm) / 1024:.0f} MiB")


if __name__ == "__main__":
    mode, addr, pid = sys.argv[1], sys.argv[2], int(sys.argv[3])
    if mode == "drain":
        lost = asyncio.run(drain(addr, pid, int(sys.argv[4]), float(sys.argv[5])))
        sys.exit(1 if lost else 0)
    memory(addr, pid, int(sys.argv[4]))
