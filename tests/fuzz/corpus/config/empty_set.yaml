grasp: {}
%%set
grasp.friction=
