"""LangGraph stages of the WORLDS flow: thin functions  state, runtime -> partial update."""
