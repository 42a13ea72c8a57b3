import sys; sys.path.insert(0,'/tmp/verify')
from engine import *
s=Sim(Y=[None,5.e6],nu=[None,0.45],E=[None,[None,0.9]],MU=[None,[None,0.05]],CED=[None,[None,300000.]],cohesion='sjkr',dt=1.0e-6)
s.add(1,(-0.00205,-0.02,0.0),0.004,2500,v=(0.02,0,0))
s.add(1,(0.00205,-0.02,0.0),0.004,2500,v=(-0.02,0,0))
s.add(1,(-0.0025,0.02,0.0),0.004,2500,v=(0.5,0,0))
s.add(1,(0.0025,0.02,0.0),0.004,2500,v=(-0.5,0,0))
s.setup()
ref=read_dump('/work/shared/regression/cohesion_sjkr/dump.cohesion_sjkr.hp')
mx=0;mxf=0;first=None
for n in range(1,30001):
    s.step()
    if n%50==0:
        for i in range(4):
            a=[s.x[i][0],s.v[i][0],s.f[i][0]]; b=ref[(n,i+1)]
            for k in range(2):
                e=abs(a[k]-b[k])/abs(b[k]) if b[k]!=0 else abs(a[k])
                mx=max(mx,e)
                if e>1e-13 and first is None: first=(n,i,k,a[k],b[k])
            if abs(b[2])>1e-9: mxf=max(mxf,abs(a[2]-b[2])/abs(b[2]))
print('sjkr max rel err x,vx',mx,'fx',mxf,'first',first,'builds',s.nbuild-1)
