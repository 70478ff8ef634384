"""Role prompts as versioned templates (reasoner, examiner, judge)."""
