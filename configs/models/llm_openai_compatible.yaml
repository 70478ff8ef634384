# LLM agents over an OpenAI-compatible server (SGLang, vLLM, ...), e.g. started with
#   python -m sglang.launch_server --model-path Qwen/Qwen2.5-VL-7B-Instruct --port 30000
# Needs the llm extra:  pip install 'worlds-flow[llm]'. A hosted provider works the same way:
# set model_provider (e.g. openai, anthropic), drop base_url and export the key in api_key_env.
backend: llm
model: Qwen/Qwen2.5-VL-7B-Instruct     # Reasoner (and Examiner/Judge unless set below)
examiner_model: null                   # multimodal model for the Examiner (default: model)
judge_model: null
model_provider: openai
base_url: http://127.0.0.1:30000/v1
api_key_env: OPENAI_API_KEY            # a local server accepts any key; none needed with base_url
temperature: 0.7
max_tokens: 4096
timeout_s: 120
max_invalid_replies: 3                 # bounded retries after invalid JSON / unknown ids
grounding_turns: 60                    # the paper's turn caps
stop_turns: 6
examiner_turns: 16
judge_turns: 16
examiner: true
