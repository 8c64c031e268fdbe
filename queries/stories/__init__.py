"""Story front ends: ToMi and Hi-ToM templated English to scenarios and queries."""

from queries.stories.model import Story, StoryQuestion

__all__ = ["Story", "StoryQuestion"]


def __dir__() -> list[str]:
    return list(__all__)
