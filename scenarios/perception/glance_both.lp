% Scenario rule file for glance_control.yaml: at time point 4 Sally sees both containers.
also_observes(c(sally, nil), box, 4).
also_observes(c(sally, nil), basket, 4).
