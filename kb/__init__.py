"""Knowledge base: data model, temporal graph, facts for the solver, persistence, fusion."""
