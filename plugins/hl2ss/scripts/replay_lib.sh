# Sourced by the scripts that stream a recording over loopback (test/live.sh, test/replay_capture.sh,
# bench/live_bench.sh, graphs/run_live_demo.sh).
# start_replay DIR LOG CELLMAP ARGS...: `CELLMAP replay ARGS...` in the background, run in DIR with its log in LOG;
# sets REPLAY_PID, REPLAY_PORT (long throw) and REPLAY_MESH_PORT (spatial mapping, when served) once it listens,
# or fails after 10 s with its log.
start_replay() {
  local dir=$1 log=$2 cellmap=$3
  shift 3
  (cd "$dir" && exec "$cellmap" replay "$@") >/dev/null 2>"$log" &
  REPLAY_PID=$!
  REPLAY_PORT=
  for _ in $(seq 100); do
    REPLAY_PORT=$(grep -o 'long throw on 127.0.0.1:[0-9]*' "$log" | grep -o '[0-9]*$' || true)
    [ -n "$REPLAY_PORT" ] && break
    sleep 0.1
  done
  [ -n "$REPLAY_PORT" ] || { cat "$log"; echo "error: the replay did not start" >&2; exit 1; }
  REPLAY_MESH_PORT=$(grep -o 'spatial mapping on 127.0.0.1:[0-9]*' "$log" | grep -o '[0-9]*$' || true)
}
