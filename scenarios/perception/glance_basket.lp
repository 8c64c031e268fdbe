% Scenario rule file for glance.yaml: at time point 4, while out of the room, Sally sees the
% basket's contents on a video link (also_observes(Chain, Site, T), rules/README.md; chains are
% written c(A1, c(A2, ... nil))).
also_observes(c(sally, nil), basket, 4).
