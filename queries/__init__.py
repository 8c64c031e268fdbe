"""Queries: the query language, answers with explanations, harnesses and the CLI."""
