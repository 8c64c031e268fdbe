% Scenario rule file for lie_control.yaml: Sally distrusts whatever Anne tells her
% (docs/semantics.md, Beliefs, stage 2: distrust(Listener, Speaker, T)). Time points 0..20
% cover the scenario's steps.
distrust(sally, anne, 0..20).
