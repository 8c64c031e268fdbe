% Scenario rule file for blind.yaml: Sally, though in the room, does not see Anne's two events
% (she has her back turned). docs/semantics.md, Perception: blind(A,E,T) removes a witness.
blind(sally, take(anne, marble), 1).
blind(sally, put(anne, marble, box), 2).
