{}
%%set
x=&a [*a]
