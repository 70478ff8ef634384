# The demo mission on the llm backend against a local llama.cpp server (no GPU, no network):
#   worlds model serve &                     # SmolLM2-135M-Instruct on 127.0.0.1:8089
#   worlds run configs/missions/helsinki_yellow_suv_local_llm.yaml
# The agents keys are those of configs/models/local_llamacpp.yaml, with the small caps a 135 M
# model on 2 CPU cores can afford (L=2, M=1, 4 grounding turns). Its decisions are a protocol
# check and a floor, not a WORLDS result. Demo map © OpenStreetMap contributors, ODbL.
mission:
  name: helsinki-yellow-suv-local-llm
  instruction: >-
    My yellow SUV is parked in the parking lot west of Helsingin päärautatieasema,
    the central railway station. Find it.
  map: demo
  scene_seed: 1
  start: {lat: 60.174041, lon: 24.935991, z: 50.0, yaw_deg: 300.0}
  target:
    object_id: scene:vehicle/26
    description: yellow SUV in parking osm:way/27558514 (scene seed 1)
flow:
  seed: 0
  reasoners: {launched: 2, retained: 1, order: deterministic}
  max_extensions: 1
agents:
  backend: llm
  model: local
  model_provider: openai
  base_url: http://127.0.0.1:8089/v1
  tool_mode: json
  response_format: llguidance  # llama.cpp's grammar field: the schema as compact JSON
  vision: false                # SmolLM2 is text-only: the Examiner grades from the detections
  temperature: 0.2
  max_tokens: 160
  tool_result_chars: 1200       # find results are long; the window is 4096 per slot
  context_items: 8             # runtime objects, detections, verdicts per prompt
  timeout_s: 600                # per attempt; a loaded 2-core CPU took 134 s for one call
  max_retries: 3
  max_invalid_replies: 1
  fallback: heuristic
  max_candidates: 4
  max_requests: 3
  grounding_turns: 3
  stop_turns: 1
  examiner_turns: 1
  judge_turns: 1
